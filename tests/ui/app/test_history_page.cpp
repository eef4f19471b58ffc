// The History page over sessions recorded through the session service.
#include <QComboBox>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>

#include "core/config/controller_factory.h"
#include "services/session/session_service.h"

#include "db/telemetry_log.h"
#include "ui/app/history/history_page.h"
#include "ui/app/history/history_plots.h"
#include "ui/app/history/history_report_actions.h"
#include "ui/app/history/history_table_model.h"
#include "ui/plot/plot_widget.h"
#include "ui_app_tests.h"

namespace exo::ui::test {
namespace {

// A free-running (not paced) recorded session of the paper's exercise, cut to `seconds`.
std::int64_t recordSession(db::Database& database, const std::string& code, double seconds) {
    services::RunRequest base;
    base.duration = seconds;
    const services::StoredRun stored = services::resolveStoredRun(database, code, "paper", base);
    auto controller = makeController(stored.run.config, stored.run.plant);
    services::SessionOptions options;
    options.command = "test";
    options.realtime = false;
    services::SessionControl control;
    const services::RecordedReport r = services::runRecordedSession(
        database, stored, db::WeightsChoice::scratch(), *controller, options, control);
    if (r.recorded.status != db::SessionStatus::Completed) {
        qWarning("session of %s: %s", code.c_str(), r.recorded.end_reason.c_str());
    }
    return r.recorded.session_id;
}

HistoryPage* showHistory(UiAppFixture& f) {
    f.window().pages()->setCurrentIndex(3);
    f.settle();  // shown: it reads the sessions through the database worker
    return qobject_cast<HistoryPage*>(f.window().pages()->widget(3));
}

QString cell(QTableView* table, int row, int column) {
    return table->model()->index(row, column).data().toString();
}

int rowOf(QTableView* table, std::int64_t id) {
    for (int row = 0; row < table->model()->rowCount(); ++row) {
        if (table->model()->index(row, HistoryTableModel::Id).data().toLongLong() == id) return row;
    }
    return -1;
}

}  // namespace

void UiAppTests::historyListsSessionsWithMetricsAndFilters() {
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    addSubjectWithElbowRange(fixture_.database(), "P-0107");
    const auto first = recordSession(fixture_.database(), "P-0042", 3.0);
    const auto second = recordSession(fixture_.database(), "P-0107", 3.0);
    HistoryPage* page = showHistory(fixture_);
    QVERIFY(page != nullptr);
    auto* table = fixture_.find<QTableView>(QStringLiteral("historyTable"));
    QCOMPARE(table->model()->rowCount(), 2);
    QCOMPARE(rowOf(table, second), 0);  // newest first
    for (const auto id : {first, second}) {
        const int row = rowOf(table, id);
        QVERIFY(row >= 0);
        QCOMPARE(cell(table, row, HistoryTableModel::Status), QStringLiteral("completed"));
        QCOMPARE(cell(table, row, HistoryTableModel::Controller),
                 QStringLiteral("Adaptive neural network (NN-ITSM)"));
        for (const int c :
             {HistoryTableModel::PeakTorqueShoulder, HistoryTableModel::PeakTorqueElbow}) {
            const QString torque = cell(table, row, c);
            QVERIFY2(torque.endsWith(QStringLiteral(" N m")), qPrintable(torque));
            QVERIFY(table->model()->index(row, c).data(HistoryTableModel::SortRole).toDouble() >
                    0.0);
        }
        // A 3 s exercise has no figure after 10 s: it says so instead of showing 0.
        QCOMPARE(cell(table, row, HistoryTableModel::RmsShoulder), QStringLiteral("—"));
    }

    auto* combo = fixture_.find<QComboBox>(QStringLiteral("historySubjectCombo"));
    QCOMPARE(combo->count(), 3);
    QCOMPARE(combo->itemText(0), QStringLiteral("All subjects"));
    combo->setCurrentIndex(combo->findData(QStringLiteral("P-0107")));
    QCOMPARE(table->model()->rowCount(), 1);
    QCOMPARE(cell(table, 0, HistoryTableModel::Subject), QStringLiteral("P-0107"));
    combo->setCurrentIndex(0);
    QCOMPARE(table->model()->rowCount(), 2);

    // Sortable: by session id, oldest first.
    table->sortByColumn(HistoryTableModel::Id, Qt::AscendingOrder);
    QCOMPARE(rowOf(table, first), 0);
}

void UiAppTests::historyOpensASessionsPlotsAndExportsIt() {
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    const auto id = recordSession(fixture_.database(), "P-0042", 3.0);
    HistoryPage* page = showHistory(fixture_);
    auto* table = fixture_.find<QTableView>(QStringLiteral("historyTable"));
    auto* open = fixture_.find<QPushButton>(QStringLiteral("openSessionButton"));
    auto* exportButton = fixture_.find<QPushButton>(QStringLiteral("exportCsvButton"));
    QVERIFY(!exportButton->isEnabled());  // nothing open yet
    table->selectRow(rowOf(table, id));
    QVERIFY(open->isEnabled());
    QTest::mouseClick(open, Qt::LeftButton);
    auto* status = fixture_.find<QLabel>(QStringLiteral("historyStatusLabel"));
    QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("samples")), 30000);

    // The therapist's view (the default): angles, errors, torques; the engineer's all eight.
    PlotWidget* plots = page->plots()->plotWidget();
    QVERIFY(plots != nullptr);
    QCOMPARE(plots->canvasCount(), plotCount(PlotView::Therapist));
    page->plots()->setView(PlotView::Engineering);
    plots = page->plots()->plotWidget();
    QVERIFY(plots != nullptr);
    QCOMPARE(plots->canvasCount(), static_cast<int>(HistoryPlots::CanvasCount));
    plots->repaint();
    for (int c = 0; c < plots->canvasCount(); ++c) {
        for (int s = 0; s < plots->canvas(c).seriesCount(); ++s) {
            QVERIFY2(plots->lastDrawnPointCount(c, s) > 0,
                     qPrintable(QStringLiteral("canvas %1 series %2").arg(c).arg(s)));
        }
    }
    // The whole session: the time axis spans the log, not a scrolling window.
    const auto totals = db::TelemetryLogReader(fixture_.database().connection()).totals(id);
    QVERIFY(totals.samples > 3000);
    QVERIFY(plots->canvas(HistoryPlots::ShoulderAngle).lastTimeWindow().t1 >= totals.t_last - 0.01);
    if (const QByteArray dir = qgetenv("EXOREHAB_HISTORY_SCREENSHOT"); !dir.isEmpty()) {
        fixture_.window().grab().save(QString::fromLocal8Bit(dir) + "/history-page.png");
    }

    // Export through the dialog, as the therapist does.
    QVERIFY(exportButton->isEnabled());
    QTest::mouseClick(exportButton, Qt::LeftButton);
    QFileDialog* dialog = page->exportDialog();
    QVERIFY(dialog != nullptr);
    const QString path = fixture_.dir() + "/exported.csv";
    dialog->selectFile(path);
    QVERIFY(QMetaObject::invokeMethod(dialog, "accept"));  // protected in QFileDialog
    QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("rows written")), 30000);
    QVERIFY2(status->text().contains(QString::number(totals.samples)), qPrintable(status->text()));
    QFile csv(path);
    QVERIFY(csv.open(QIODevice::ReadOnly));
    qint64 lines = 0;
    while (!csv.atEnd()) {
        csv.readLine();
        ++lines;
    }
    QCOMPARE(lines, totals.samples + 2);  // the units line, the header, the samples

    // A folder that does not exist: the error, and no file.
    const QString bad = fixture_.dir() + "/no-such-folder/x.csv";
    QVERIFY(page->exportCsvTo(bad));
    QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("failed")), 30000);
    QVERIFY2(status->text().contains(bad), qPrintable(status->text()));
    QVERIFY(!QFile::exists(bad));
}

void UiAppTests::historyWritesThePdfReports() {
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    addSubjectWithElbowRange(fixture_.database(), "P-0107");
    const auto id = recordSession(fixture_.database(), "P-0042", 3.0);
    recordSession(fixture_.database(), "P-0042", 3.0);
    recordSession(fixture_.database(), "P-0107", 3.0);
    HistoryPage* page = showHistory(fixture_);
    auto* sessionButton = fixture_.find<QPushButton>(QStringLiteral("sessionReportButton"));
    auto* progressButton = fixture_.find<QPushButton>(QStringLiteral("progressReportButton"));
    QVERIFY(sessionButton != nullptr && progressButton != nullptr);
    QVERIFY(!sessionButton->accessibleName().isEmpty());
    QVERIFY(!progressButton->accessibleName().isEmpty());
    // Nothing open, every subject shown: no target for either report.
    QVERIFY(!sessionButton->isEnabled());
    QVERIFY(!progressButton->isEnabled());

    QVERIFY(page->openSession(id));
    QVERIFY(sessionButton->isEnabled());
    QVERIFY(progressButton->isEnabled());  // the open session's subject
    QTest::mouseClick(sessionButton, Qt::LeftButton);
    QFileDialog* dialog = page->reports()->dialog();
    QVERIFY(dialog != nullptr);
    const QString pdf = fixture_.dir() + "/session.pdf";
    dialog->selectFile(pdf);
    QSignalSpy done(page->reports(), &HistoryReportActions::finished);
    QVERIFY(QMetaObject::invokeMethod(dialog, "accept"));
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
    QVERIFY2(done.at(0).at(0).toBool(), qPrintable(done.at(0).at(1).toString()));
    auto* status = fixture_.find<QLabel>(QStringLiteral("historyStatusLabel"));
    QVERIFY2(status->text().contains(QStringLiteral("5 pages")), qPrintable(status->text()));
    QFile file(pdf);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.read(5) == "%PDF-");

    // The progress report of the subject the page is filtered by.
    page->filterBySubject(QStringLiteral("P-0107"));
    const QString progress = fixture_.dir() + "/progress.pdf";
    QVERIFY(page->reports()->writeProgressReport(progress));
    QVERIFY(!progressButton->isEnabled());  // one report at a time
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 2, 60000);
    QVERIFY2(done.at(1).at(0).toBool(), qPrintable(done.at(1).at(1).toString()));
    QVERIFY2(done.at(1).at(1).toString().contains(QStringLiteral("P-0107")),
             qPrintable(done.at(1).at(1).toString()));
    QVERIFY(QFile::exists(progress));

    // A folder that does not exist: the error in the status line, no file.
    const QString bad = fixture_.dir() + "/no-such-folder/r.pdf";
    QVERIFY(page->reports()->writeSessionReport(bad));
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 3, 60000);
    QVERIFY(!done.at(2).at(0).toBool());
    QVERIFY2(status->text().contains(bad), qPrintable(status->text()));
    QVERIFY(!QFile::exists(bad));
}

}  // namespace exo::ui::test
