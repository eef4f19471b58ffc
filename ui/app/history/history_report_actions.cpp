#include "ui/app/history/history_report_actions.h"

#include <exception>

#include <QFileDialog>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QPushButton>
#include <QtConcurrent/QtConcurrentRun>

#include "db/database.h"
#include "services/records/session_records.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/common/form_widgets.h"
#include "ui/report/progress_report.h"
#include "ui/report/session_report.h"

namespace exo::ui {
namespace {

struct ReportResult {
    bool ok = false;
    int pages = 0;
    QString error;
};

}  // namespace

HistoryReportActions::HistoryReportActions(QString database_path, const CurrentUser& user,
                                           QHBoxLayout* row, QWidget* parent)
    : QObject(parent), database_path_(std::move(database_path)), user_(user), parent_(parent) {
    session_button_ =
        makeButton(QStringLiteral("sessionReportButton"), tr("Session report (PDF)…"), parent);
    session_button_->setToolTip(tr("A PDF of the open session: metrics, plots and events"));
    progress_button_ =
        makeButton(QStringLiteral("progressReportButton"), tr("Progress report (PDF)…"), parent);
    progress_button_->setToolTip(
        tr("A PDF of the subject's sessions with trends, warm-started sessions marked"));
    row->addWidget(session_button_);
    row->addWidget(progress_button_);
    connect(session_button_, &QPushButton::clicked, this, [this] { askPath(true); });
    connect(progress_button_, &QPushButton::clicked, this, [this] { askPath(false); });
    updateButtons();
}

void HistoryReportActions::setTargets(std::int64_t session_id, const QString& subject_code) {
    session_id_ = session_id;
    subject_ = subject_code;
    updateButtons();
}

void HistoryReportActions::updateButtons() {
    session_button_->setEnabled(session_id_ != 0 && !busy_);
    progress_button_->setEnabled(!subject_.isEmpty() && !busy_);
}

void HistoryReportActions::askPath(bool session) {
    if (dialog_ != nullptr || busy_) return;
    dialog_ = new QFileDialog(parent_, session ? tr("Save the session's report as PDF")
                                               : tr("Save the subject's progress report as PDF"));
    dialog_->setObjectName(QStringLiteral("reportPdfDialog"));
    dialog_->setAcceptMode(QFileDialog::AcceptSave);
    dialog_->setNameFilter(tr("PDF files (*.pdf)"));
    dialog_->setDefaultSuffix(QStringLiteral("pdf"));
    dialog_->setOption(QFileDialog::DontUseNativeDialog);
    dialog_->selectFile(session ? QStringLiteral("session-%1.pdf").arg(session_id_)
                                : QStringLiteral("progress-%1.pdf").arg(subject_));
    dialog_->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog_, &QFileDialog::fileSelected, this, [this, session](const QString& path) {
        session ? writeSessionReport(path) : writeProgressReport(path);
    });
    connect(dialog_, &QFileDialog::finished, this, [this] { dialog_ = nullptr; });
    dialog_->open();
}

bool HistoryReportActions::writeSessionReport(const QString& path) {
    if (session_id_ == 0 || busy_) return false;
    busy_ = true;
    updateButtons();
    const std::int64_t id = session_id_;
    emit started(tr("Writing the report of session %1 to %2…").arg(id).arg(path));
    auto* watcher = new QFutureWatcher<ReportResult>(this);
    connect(watcher, &QFutureWatcher<ReportResult>::finished, this, [this, watcher, id, path] {
        const ReportResult r = watcher->result();
        watcher->deleteLater();
        busy_ = false;
        updateButtons();
        emit finished(r.ok, r.ok ? tr("Report of session %1 (%2 pages) written to %3.")
                                       .arg(id)
                                       .arg(r.pages)
                                       .arg(path)
                                 : tr("The report of session %1 failed: %2").arg(id).arg(r.error));
    });
    // Only values cross to the worker: the page may be gone when it ends.
    watcher->setFuture(QtConcurrent::run([file = database_path_.toStdString(), id, path,
                                          actor = user_.actor()] {
        ReportResult r;
        try {
            records::requireExport(actor);
            db::Database database(file);
            r.pages = exo::ui::writeSessionReport(report::loadSessionReportData(database, id), path)
                          .pages;
            records::recordReportExport(database.connection(), actor,
                                        {id, std::nullopt, path.toStdString()});
            r.ok = true;
        } catch (const std::exception& e) {
            r.error = QString::fromUtf8(e.what());
        }
        return r;
    }));
    return true;
}

bool HistoryReportActions::writeProgressReport(const QString& path) {
    if (subject_.isEmpty() || busy_) return false;
    busy_ = true;
    updateButtons();
    const QString code = subject_;
    emit started(tr("Writing the progress report of %1 to %2…").arg(code, path));
    auto* watcher = new QFutureWatcher<ReportResult>(this);
    connect(watcher, &QFutureWatcher<ReportResult>::finished, this, [this, watcher, code, path] {
        const ReportResult r = watcher->result();
        watcher->deleteLater();
        busy_ = false;
        updateButtons();
        emit finished(r.ok, r.ok ? tr("Progress report of %1 (%2 pages) written to %3.")
                                       .arg(code)
                                       .arg(r.pages)
                                       .arg(path)
                                 : tr("The progress report of %1 failed: %2").arg(code, r.error));
    });
    watcher->setFuture(QtConcurrent::run([file = database_path_.toStdString(),
                                          code = code.toStdString(), path, actor = user_.actor()] {
        ReportResult r;
        try {
            records::requireExport(actor);
            db::Database database(file);
            r.pages =
                exo::ui::writeProgressReport(report::loadProgressReportData(database, code), path)
                    .pages;
            records::recordReportExport(database.connection(), actor,
                                        {std::nullopt, code, path.toStdString()});
            r.ok = true;
        } catch (const std::exception& e) {
            r.error = QString::fromUtf8(e.what());
        }
        return r;
    }));
    return true;
}

}  // namespace exo::ui
