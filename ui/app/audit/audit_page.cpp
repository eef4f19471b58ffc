#include "ui/app/audit/audit_page.h"

#include <utility>

#include <QCheckBox>
#include <QDateEdit>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableView>
#include <QTimeZone>
#include <QVBoxLayout>

#include "db/audit_log.h"
#include "services/accounts/permission_denied.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/audit/audit_table_model.h"
#include "ui/app/audit/audit_text.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/common/form_widgets.h"

namespace exo::ui {

AuditPage::AuditPage(AppContext& context, QWidget* parent) : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("auditPage"));
    setAccessibleName(tr("Audit"));
    model_ = new AuditTableModel(this);
    table_ = new QTableView(this);
    table_->setObjectName(QStringLiteral("auditTable"));
    table_->setAccessibleName(tr("Audit trail"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setWordWrap(false);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(AuditTableModel::Changes,
                                                     QHeaderView::Stretch);

    subject_ = makeLineEdit(QStringLiteral("auditSubjectFilter"), tr("Subject code"),
                            tr("subject code"), this);
    user_ = makeLineEdit(QStringLiteral("auditUserFilter"), tr("User name"), tr("user name"), this);
    since_on_ = new QCheckBox(tr("Since"), this);
    since_on_->setObjectName(QStringLiteral("auditSinceCheck"));
    since_ = new QDateEdit(QDate::currentDate(), this);
    since_->setObjectName(QStringLiteral("auditSinceDate"));
    since_->setAccessibleName(tr("First day shown"));
    since_->setCalendarPopup(true);
    since_->setEnabled(false);
    verify_ = makeButton(QStringLiteral("auditVerifyButton"), tr("Verify chain"), this);
    verify_->setToolTip(
        tr("Check every row's hash and its link to the row before: any row "
           "changed or removed since it was written is found."));
    result_ = new QLabel(this);
    result_->setObjectName(QStringLiteral("auditVerifyResult"));
    result_->setWordWrap(true);
    result_->setTextFormat(Qt::PlainText);
    error_ = makeErrorLabel(QStringLiteral("auditError"), this);

    auto* filters = new QHBoxLayout;
    filters->addWidget(new QLabel(tr("Subject"), this));
    filters->addWidget(subject_);
    filters->addWidget(new QLabel(tr("User"), this));
    filters->addWidget(user_);
    filters->addWidget(since_on_);
    filters->addWidget(since_);
    filters->addStretch(1);
    filters->addWidget(verify_);
    auto* column = new QVBoxLayout(this);
    column->addLayout(filters);
    column->addWidget(result_);
    column->addWidget(error_);
    column->addWidget(table_, 1);

    connect(subject_, &QLineEdit::editingFinished, this, &AuditPage::refresh);
    connect(user_, &QLineEdit::editingFinished, this, &AuditPage::refresh);
    connect(since_on_, &QCheckBox::toggled, since_, &QWidget::setEnabled);
    connect(since_on_, &QCheckBox::toggled, this, &AuditPage::refresh);
    connect(since_, &QDateEdit::dateChanged, this, &AuditPage::refresh);
    connect(verify_, &QPushButton::clicked, this, &AuditPage::verify);
    DatabaseWorker* w = &context_.worker;
    connect(w, &DatabaseWorker::auditChanged, this, &AuditPage::changed);
    connect(w, &DatabaseWorker::subjectsChanged, this, &AuditPage::changed);
    connect(w, &DatabaseWorker::exercisesChanged, this, &AuditPage::changed);
    connect(w, &DatabaseWorker::sessionsChanged, this, &AuditPage::changed);
    connect(w, &DatabaseWorker::weightsChanged, this, &AuditPage::changed);
}

void AuditPage::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    if (stale_) refresh();
}

void AuditPage::changed() {
    stale_ = true;
    if (isVisible()) refresh();
}

void AuditPage::refresh() {
    if (!context_.user.signedIn()) return;
    stale_ = false;
    db::AuditFilter filter;
    if (const QString s = subject_->text().trimmed(); !s.isEmpty())
        filter.subject_code = s.toStdString();
    if (const QString u = user_->text().trimmed(); !u.isEmpty()) filter.user_name = u.toStdString();
    if (since_on_->isChecked()) {
        // The day starts at local midnight; the trail keeps UTC.
        const QDateTime start(since_->date(), QTime(0, 0), QTimeZone::systemTimeZone());
        filter.since = start.toUTC().toString(Qt::ISODateWithMs).toStdString();
    }
    using Read = std::pair<std::vector<db::AuditRow>, AuditEndCauses>;
    context_.worker.request<Read>(
        this,
        [filter, actor = context_.user.actor()](db::Connection& c) {
            accounts::require(actor, accounts::Permission::ViewAudit);
            std::vector<db::AuditRow> rows = db::audit::list(c, filter);
            AuditEndCauses ends = readAuditEndCauses(c, rows);
            return Read{std::move(rows), std::move(ends)};
        },
        [this](DbResult<Read> r) {
            setFieldError(
                error_, r.ok() ? QString() : tr("The audit trail cannot be read: %1").arg(r.error));
            if (r.ok()) model_->setRows(std::move(r.value->first), std::move(r.value->second));
            emit refreshed();
        });
}

void AuditPage::verify() {
    if (!context_.user.signedIn()) return;
    verify_->setEnabled(false);
    result_->setText(tr("Verifying the chain…"));
    context_.worker.request<db::AuditVerification>(
        this,
        [actor = context_.user.actor()](db::Connection& c) {
            accounts::require(actor, accounts::Permission::ViewAudit);
            return db::audit::verify(c);
        },
        [this](DbResult<db::AuditVerification> r) {
            verify_->setEnabled(true);
            const bool ok = r.ok() && r.value->ok;
            result_->setText(r.ok() ? AuditText::verification(*r.value)
                                    : tr("The chain could not be verified: %1").arg(r.error));
            result_->setStyleSheet(ok ? QStringLiteral("color: #1e6b30; font-weight: bold;")
                                      : QStringLiteral("color: #b00020; font-weight: bold;"));
            emit verified(ok);
        });
}

}  // namespace exo::ui
