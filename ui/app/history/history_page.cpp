#include "ui/app/history/history_page.h"

#include <exception>

#include <QComboBox>
#include <QFileDialog>
#include <QFutureWatcher>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "db/subject_repository.h"
#include "services/records/session_records.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/audit/audit_change_text.h"
#include "ui/app/common/database_reads.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/common/form_widgets.h"
#include "ui/app/history/history_log_loader.h"
#include "ui/app/history/history_plots.h"
#include "ui/app/history/history_report_actions.h"
#include "ui/app/history/history_table_model.h"
#include "ui/report/controller_text.h"
#include "ui/report/session_text.h"

namespace exo::ui {
namespace {

constexpr double kDefaultDelta = 0.2;  // the paper's dead-zone width, when none is stored

struct ExportResult {
    bool ok = false;
    std::int64_t rows = 0;
    QString error;
};

}  // namespace

HistoryPage::HistoryPage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("historyPage"));
    setAccessibleName(tr("History"));
    model_ = new HistoryTableModel(this);
    proxy_ = new QSortFilterProxyModel(this);
    proxy_->setSourceModel(model_);
    proxy_->setSortRole(HistoryTableModel::SortRole);
    proxy_->setFilterRole(HistoryTableModel::SubjectRole);

    subject_combo_ = new QComboBox(this);
    subject_combo_->setObjectName(QStringLiteral("historySubjectCombo"));
    subject_combo_->setAccessibleName(tr("Show the sessions of"));
    auto* subject_label = new QLabel(tr("Subject:"), this);
    subject_label->setBuddy(subject_combo_);

    table_ = new QTableView(this);
    table_->setObjectName(QStringLiteral("historyTable"));
    table_->setAccessibleName(tr("Stored sessions"));
    table_->setModel(proxy_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSortingEnabled(true);
    table_->sortByColumn(HistoryTableModel::Id, Qt::DescendingOrder);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(false);
    table_->setWordWrap(false);

    open_button_ = makeButton(QStringLiteral("openSessionButton"), tr("Open"), this);
    export_button_ = makeButton(QStringLiteral("exportCsvButton"), tr("Export CSV..."), this);
    open_title_ = new QLabel(tr("No session open: select one and press Open."), this);
    open_title_->setObjectName(QStringLiteral("historyOpenTitle"));
    QFont f = open_title_->font();
    f.setBold(true);
    open_title_->setFont(f);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("historyStatusLabel"));
    status_->setAccessibleName(tr("History status"));
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    plots_ = new HistoryPlots(this);

    auto* filter_row = new QHBoxLayout;
    filter_row->addWidget(subject_label);
    filter_row->addWidget(subject_combo_);
    filter_row->addStretch(1);
    actions_ = new QHBoxLayout;
    actions_->addWidget(open_button_);
    actions_->addWidget(export_button_);
    reports_ = new HistoryReportActions(QString::fromStdString(context_.database.path()),
                                        context_.user, actions_, this);
    actions_->addWidget(open_title_, 1);

    auto* top = new QWidget(this);
    auto* top_layout = new QVBoxLayout(top);
    top_layout->setContentsMargins(0, 0, 0, 0);
    top_layout->addLayout(filter_row);
    top_layout->addWidget(table_, 1);
    top_layout->addLayout(actions_);
    top_layout->addWidget(status_);
    auto* splitter = new QSplitter(Qt::Vertical, this);
    splitter->setObjectName(QStringLiteral("historySplitter"));
    splitter->addWidget(top);
    splitter->addWidget(plots_);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 3);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(splitter);

    loader_ = new HistoryLogLoader(context_.database.path(), this);
    connect(loader_, &HistoryLogLoader::loaded, this, &HistoryPage::onLoaded);
    connect(subject_combo_, &QComboBox::currentIndexChanged, this,
            [this] { filterBySubject(subject_combo_->currentData().toString()); });
    connect(table_, &QTableView::doubleClicked, this, &HistoryPage::openSelected);
    connect(open_button_, &QPushButton::clicked, this, &HistoryPage::openSelected);
    connect(export_button_, &QPushButton::clicked, this, &HistoryPage::askExportPath);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &HistoryPage::updateButtons);
    connect(reports_, &HistoryReportActions::started, status_, &QLabel::setText);
    connect(reports_, &HistoryReportActions::finished, this,
            [this](bool, const QString& message) { status_->setText(message); });
    // A session ended or a subject changed (a new code, an archive): the list is stale.
    connect(&context_.worker, &DatabaseWorker::sessionsChanged, this, &HistoryPage::refresh);
    connect(&context_.worker, &DatabaseWorker::subjectsChanged, this, &HistoryPage::refresh);
    refresh();
}

void HistoryPage::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    refresh();
}

void HistoryPage::refresh() {
    context_.worker.request<SessionList>(
        this,
        [](db::Connection& c) {
            DatabaseReads reads(c);
            return SessionList{reads.sessions(), reads.subjects(true)};
        },
        [this](DbResult<SessionList> r) {
            if (!r.ok()) {
                status_->setText(tr("Could not read the sessions: %1").arg(r.error));
                return;
            }
            showSessions(std::move(*r.value));
        });
}

void HistoryPage::showSessions(SessionList list) {
    const std::int64_t selected = selectedSessionId();
    const QString subject = subject_combo_->currentData().toString();
    model_->setSessions(std::move(list.sessions));
    {
        const QSignalBlocker block(subject_combo_);
        subject_combo_->clear();
        subject_combo_->addItem(tr("All subjects"), QString());
        for (const auto& s : list.subjects) {
            const QString code = QString::fromStdString(s.code);
            subject_combo_->addItem(code, code);
        }
        const int keep = subject_combo_->findData(subject);
        subject_combo_->setCurrentIndex(keep < 0 ? 0 : keep);
    }
    filterBySubject(subject_combo_->currentData().toString());
    if (const int row = modelRow(selected); row >= 0) {
        table_->selectRow(proxy_->mapFromSource(model_->index(row, 0)).row());
    }
    updateButtons();
    emit refreshed();
}

void HistoryPage::filterBySubject(const QString& code) {
    if (const int i = subject_combo_->findData(code);
        i >= 0 && i != subject_combo_->currentIndex()) {
        subject_combo_->setCurrentIndex(i);  // comes back here through the signal
        return;
    }
    proxy_->setFilterRegularExpression(code.isEmpty()
                                           ? QRegularExpression()
                                           : QRegularExpression(QRegularExpression::anchoredPattern(
                                                 QRegularExpression::escape(code))));
    updateButtons();
}

int HistoryPage::modelRow(std::int64_t session_id) const {
    for (int row = 0; row < model_->rowCount(); ++row) {
        if (model_->session(row)->id == session_id) return row;
    }
    return -1;
}

std::int64_t HistoryPage::selectedSessionId() const {
    const auto rows = table_->selectionModel()->selectedRows();
    if (rows.isEmpty()) return 0;
    return rows.front().data(HistoryTableModel::SessionIdRole).toLongLong();
}

void HistoryPage::updateButtons() {
    open_button_->setEnabled(selectedSessionId() != 0);
    export_button_->setEnabled(open_id_ != 0 && !exporting_);
    // The progress report: the subject the page shows, else the open session's.
    QString subject = subject_combo_->currentData().toString();
    if (const int row = modelRow(open_id_); subject.isEmpty() && row >= 0) {
        subject = QString::fromStdString(model_->session(row)->subject_code);
    }
    reports_->setTargets(open_id_, subject);
}

void HistoryPage::openSelected() {
    if (const std::int64_t id = selectedSessionId(); id != 0) openSession(id);
}

bool HistoryPage::openSession(std::int64_t session_id) {
    const int row = modelRow(session_id);
    if (row < 0) return false;
    const db::SessionRecord& r = *model_->session(row);
    open_id_ = session_id;
    plots_->clear();
    open_title_->setText(
        tr("Session %1 · %2 · %3 · %4 on %5")
            .arg(session_id)
            .arg(QString::fromStdString(r.subject_code), SessionText::localTime(r.started_at),
                 ControllerText::name(r.controller_kind), SessionText::backend(r.backend)));
    status_->setText(tr("Loading session %1…").arg(session_id));
    loader_->load(session_id);
    updateButtons();
    return true;
}

void HistoryPage::onLoaded(const std::shared_ptr<const report::SessionSeries>& series) {
    if (!series || series->session_id != open_id_) return;
    if (!series->error.empty()) {
        status_->setText(tr("The log of session %1 cannot be read: %2")
                             .arg(series->session_id)
                             .arg(QString::fromStdString(series->error)));
        return;
    }
    if (series->samples == 0) {
        status_->setText(tr("Session %1 has no stored samples to plot.").arg(series->session_id));
        return;
    }
    const int row = modelRow(series->session_id);
    const auto* metrics = row >= 0 ? model_->metrics(row) : nullptr;
    const double delta = metrics && metrics->delta ? *metrics->delta : kDefaultDelta;
    plots_->show(series, delta);
    status_->setText(
        tr("Session %1: %2, plotted over the whole session.")
            .arg(series->session_id)
            .arg(SessionText::recorded(series->samples, series->t_last - series->t_first)));
    emit sessionLoaded(series->session_id);
}

void HistoryPage::askExportPath() {
    if (open_id_ == 0 || export_dialog_ != nullptr) return;
    export_dialog_ = new QFileDialog(this, tr("Export the session's log as CSV"));
    export_dialog_->setObjectName(QStringLiteral("exportCsvDialog"));
    export_dialog_->setAcceptMode(QFileDialog::AcceptSave);
    export_dialog_->setNameFilter(tr("CSV files (*.csv)"));
    export_dialog_->setDefaultSuffix(QStringLiteral("csv"));
    export_dialog_->setOption(QFileDialog::DontUseNativeDialog);
    export_dialog_->selectFile(QStringLiteral("session-%1.csv").arg(open_id_));
    export_dialog_->setAttribute(Qt::WA_DeleteOnClose);
    connect(export_dialog_, &QFileDialog::fileSelected, this,
            [this](const QString& path) { exportCsvTo(path); });
    connect(export_dialog_, &QFileDialog::finished, this, [this] { export_dialog_ = nullptr; });
    export_dialog_->open();
}

bool HistoryPage::exportCsvTo(const QString& path) {
    if (open_id_ == 0 || exporting_) return false;
    exporting_ = true;
    updateButtons();
    const std::int64_t id = open_id_;
    status_->setText(tr("Exporting session %1 to %2…").arg(id).arg(path));
    auto* watcher = new QFutureWatcher<ExportResult>(this);
    connect(watcher, &QFutureWatcher<ExportResult>::finished, this, [this, watcher, id, path] {
        const ExportResult r = watcher->result();
        watcher->deleteLater();
        exporting_ = false;
        updateButtons();
        const QString message =
            r.ok ? tr("Session %1: %2 rows written to %3.").arg(id).arg(r.rows).arg(path)
                 : tr("The CSV export of session %1 failed: %2").arg(id).arg(r.error);
        status_->setText(message);
        emit exportFinished(r.ok, message);
    });
    // Its own connection on the worker: the GUI thread's stays free.
    watcher->setFuture(
        QtConcurrent::run([file = context_.database.path(), id, target = path.toStdString(),
                           actor = context_.user.actor()] {
            ExportResult r;
            try {
                db::Database database(file);
                r.rows = records::exportSessionCsv(database, actor, id, target);  // recorded
                r.ok = true;
            } catch (const std::exception& e) {
                r.error = QString::fromUtf8(e.what());
            }
            return r;
        }));
    return true;
}

}  // namespace exo::ui
