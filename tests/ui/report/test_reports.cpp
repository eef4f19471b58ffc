// The PDF reports of recorded sessions (ui/report): what they hold, read back with poppler's
// pdftotext / pdftoppm / pdffonts; that each plot is drawn; bad input and unfinished sessions.
#include <cmath>
#include <set>

#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLocale>
#include <QRegularExpression>
#include <QTest>
#include <nlohmann/json.hpp>

#include "core/runtime/session_types.h"
#include "db/session_repository.h"
#include "db/telemetry_log.h"
#include "report_fixture.h"
#include "services/session/event_lines.h"
#include "ui/report/event_clock_text.h"
#include "ui/report/event_text.h"
#include "ui/report/progress_report.h"
#include "ui/report/report_document.h"
#include "ui/report/session_report.h"
#include "ui/report/session_report_tables.h"
#include "ui/report/session_text.h"

namespace exo::ui::test {
namespace {

constexpr double kDeg = 57.29577951308232;

QString degrees(double rad) { return QLocale().toString(rad * kDeg, 'f', 3); }

QRect scaled(const QRectF& device_rect, int dpi) {
    const double k = dpi / static_cast<double>(ReportDocument::kResolution);
    const QRectF r(device_rect.topLeft() * k, device_rect.size() * k);
    return r.toAlignedRect().adjusted(2, 2, -2, -2);  // inside the frame line
}

QStringList filesIn(const QString& dir) {
    return QDir(dir).entryList(QDir::Files | QDir::NoDotAndDotDot);
}

}  // namespace

class ReportTests : public QObject {
    Q_OBJECT

  private slots:
    void initTestCase() {
        if (!havePoppler()) QSKIP("poppler-utils (pdftotext, pdftoppm) are not installed");
    }

    // verifies: RC-41
    void sessionReportHoldsTheSessionAndDrawsEachPlot() {
        ReportFixture f;
        f.addSubject("P-0042");
        const auto id = f.record("P-0042", 12.0);
        f.database().connection();
        db::SessionRepository(f.database().connection()).setNote(id, "Arm relaxed, no pain.");
        const auto data = report::loadSessionReportData(f.database(), id);
        QVERIFY(data.session.status == db::SessionStatus::Completed);
        const QString pdf = f.path(QStringLiteral("session.pdf"));
        const SessionReportLayout layout = writeSessionReport(data, pdf);

        // Summary; parameters and timing; angles and errors; torques, ||s||, ||W_hat||; events.
        QCOMPARE(layout.pages, 5);
        QCOMPARE(layout.plot_pages[ShoulderAngle], 3);
        QCOMPARE(layout.plot_pages[ElbowError], 3);
        QCOMPARE(layout.plot_pages[ShoulderTorque], 4);
        QCOMPARE(layout.plot_pages[WNorm], 4);
        QCOMPARE(pdfPages(pdf), 5);
        const QString text = pdfText(pdf);
        QCOMPARE(text.count(QChar('\f')), 5);
        // The subject's code on every page (the header), and "Page i of 4".
        for (const QString& page : text.split(QChar('\f'), Qt::SkipEmptyParts)) {
            if (page.trimmed().isEmpty()) continue;
            QVERIFY2(page.contains(QStringLiteral("Subject P-0042")), qPrintable(page.left(300)));
        }
        for (int i = 1; i <= 5; ++i) QVERIFY(text.contains(QStringLiteral("Page %1 of 5").arg(i)));
        QVERIFY(text.contains(QStringLiteral("Arm relaxed, no pain.")));
        QVERIFY(text.contains(QStringLiteral("NN-ITSM (learning)")));
        QVERIFY(text.contains(QStringLiteral("born 1958")));

        // The stored metrics, as stored (degrees, three decimals).
        const auto m = nlohmann::json::parse(*data.session.metrics_json);
        for (int j = 0; j < 2; ++j) {
            for (const char* key :
                 {"rms_error_after_10s", "max_abs_error_after_10s", "rms_error"}) {
                const QString v = degrees(m[key][j].get<double>());
                QVERIFY2(text.contains(v),
                         qPrintable(QStringLiteral("%1[%2] = %3").arg(key).arg(j).arg(v)));
            }
            const QString peak = QLocale().toString(m["peak_abs_u"][j].get<double>(), 'f', 2);
            QVERIFY2(text.contains(peak), qPrintable(peak));
        }
        QVERIFY(m["last_time_s_above_delta"].is_number());
        const QString surface =
            QLocale().toString(m["last_time_s_above_delta"].get<double>(), 'f', 3);
        QVERIFY2(text.contains(QStringLiteral("%1 s (the last time").arg(surface)),
                 qPrintable(surface));
        QVERIFY(text.contains(QStringLiteral("no: the learned weights started at zero")));

        // Every event, with its time; the heading counts the rows shown (a run of stalls is one
        // row, the state machine's internal steps none).
        const auto events = db::TelemetryLogReader(f.database().connection()).events(id);
        QVERIFY(events.size() >= 3);
        int rows = 0;
        for (const auto& line : services::eventLines(events))
            rows += EventText::line(line, &EventClockText::at).isEmpty() ? 0 : 1;
        QVERIFY2(text.contains(QStringLiteral("Events (%1)").arg(rows)), qPrintable(text));
        // Worded from their codes; the state machine's internal steps are left out. (KC: the
        // PDF's text has the "fi" ligature as one character.)
        const QString flowing = text.normalized(QString::NormalizationForm_KC).simplified();
        int shown = 0;
        for (const auto& e : events) {
            const QString words = EventText::event(e);
            if (words.isEmpty()) continue;
            ++shown;
            QVERIFY2(flowing.contains(words), qPrintable(words));
            QVERIFY2(text.contains(EventText::kind(e.code)), qPrintable(EventText::kind(e.code)));
            // The code's name is for the CSV and JSON, not the therapist's report.
            QVERIFY2(!text.contains(QString::fromStdString(e.code_name)), e.code_name.c_str());
        }
        QVERIFY(shown >= 2);
        QVERIFY(!text.contains(QStringLiteral("->")));

        // Each of the eight plots has its series drawn inside its frame.
        constexpr int kDpi = 100;  // a curve (1/96 inch wide) is about a pixel
        QImage pages[2] = {pdfPage(pdf, 3, kDpi), pdfPage(pdf, 4, kDpi)};
        QVERIFY(!pages[0].isNull() && !pages[1].isNull());
        for (int i = 0; i < CanvasCount; ++i) {
            const QImage& page = pages[layout.plot_pages[static_cast<std::size_t>(i)] - 3];
            const QRect frame = scaled(layout.plot_frames[static_cast<std::size_t>(i)], kDpi);
            QVERIFY2(frame.width() > 100 && frame.height() > 50, qPrintable(QString::number(i)));
            QVERIFY(layout.drawn_points[static_cast<std::size_t>(i)] > 100);
            const int coloured = colouredPixels(page, frame);
            QVERIFY2(coloured > 40,
                     qPrintable(QStringLiteral("plot %1: %2 coloured pixels in %3,%4 %5x%6")
                                    .arg(i)
                                    .arg(coloured)
                                    .arg(frame.x())
                                    .arg(frame.y())
                                    .arg(frame.width())
                                    .arg(frame.height())));
        }
        // The summary page has no plot: the same frames there are (nearly) without colour.
        const QImage first = pdfPage(pdf, 1, kDpi);
        QVERIFY(colouredPixels(first, scaled(layout.plot_frames[0], kDpi)) < 40);

        // Every font is embedded.
        const QString fonts = pdfFonts(pdf);
        const QStringList lines = fonts.split('\n', Qt::SkipEmptyParts);
        QVERIFY(lines.size() >= 3);  // two header lines, then one a font
        for (int i = 2; i < lines.size(); ++i) {
            const QStringList cols = lines[i].split(' ', Qt::SkipEmptyParts);
            QVERIFY2(cols.size() >= 5 && cols[cols.size() - 5] == QStringLiteral("yes"),
                     qPrintable(lines[i]));
        }
        // Nothing but the PDF next to the database.
        for (const QString& name : filesIn(f.dir())) {
            QVERIFY2(name == QStringLiteral("session.pdf") ||
                         name.startsWith(QStringLiteral("r.sqlite")),
                     qPrintable(name));
        }
    }

    void warmStartIsNamedWithItsSession() {
        ReportFixture f;
        f.addSubject("P-0007");
        const auto first = f.record("P-0007", 4.0);
        const auto second = f.record("P-0007", 4.0, true);
        const auto data = report::loadSessionReportData(f.database(), second);
        QVERIFY(data.initial_weights.has_value());
        const QString pdf = f.path(QStringLiteral("warm.pdf"));
        writeSessionReport(data, pdf);
        const QString text = pdfText(pdf).simplified();
        QVERIFY2(
            text.contains(
                QStringLiteral("yes: learned weights version 1, learned in session %1").arg(first)),
            qPrintable(text.left(2000)));
    }

    void manyEventsFlowOverPagesWithTheirHeader() {
        ReportFixture f;
        f.addSubject("P-0008");
        auto data = report::loadSessionReportData(f.database(), f.record("P-0008", 2.0));
        // Distinct words (the joint's angle in 0.1 degree steps) on each row.
        const auto angle = [](int i) { return 1.0 + i * 0.1 / kDeg; };
        for (int i = 0; i < 150; ++i) {
            db::StoredEvent e;
            e.t = 1.0 + i * 0.01;
            e.code = static_cast<int>(EventCode::PositionLimit);
            e.code_name = "position_limit";
            e.joint = 0;
            e.value1 = angle(i);
            e.value2 = 1.0;
            data.events.push_back(e);
        }
        const QString pdf = f.path(QStringLiteral("events.pdf"));
        const auto layout = writeSessionReport(data, pdf);
        QVERIFY(layout.pages >= 7);  // 150 rows do not fit on one page
        QCOMPARE(pdfPages(pdf), layout.pages);
        const QString text = pdfText(pdf);
        for (int i = 0; i < 150; ++i) {
            const QString words = QStringLiteral("Shoulder beyond its range of motion: %1°")
                                      .arg(QLocale().toString(angle(i) * kDeg, 'f', 1));
            QVERIFY2(text.contains(words), qPrintable(words));
        }
        QVERIFY(
            text.contains(QStringLiteral("Events (%1)").arg(session_tables::eventRowCount(data))));
        QVERIFY(session_tables::eventRowCount(data) >= 150);
        // The table's header on each of its pages.
        const QStringList pages = text.split(QChar('\f'));
        for (int p = 5; p < layout.pages; ++p) {
            QVERIFY2(pages[p].contains(QStringLiteral("What happened")),
                     qPrintable(QString::number(p)));
        }
    }

    void progressReportListsEverySessionOfTheSubject() {
        ReportFixture f;
        f.addSubject("P-0100");
        f.addSubject("P-0200");
        std::vector<std::int64_t> mine{f.record("P-0100", 12.0)};
        const auto other = f.record("P-0200", 3.0);
        mine.push_back(f.record("P-0100", 12.0, true));
        mine.push_back(f.record("P-0100", 12.0, true));
        const auto data = report::loadProgressReportData(f.database(), "P-0100");
        QCOMPARE(data.sessions.size(), mine.size());
        QCOMPARE(data.warmStartedCount(), 2);
        const QString pdf = f.path(QStringLiteral("progress.pdf"));
        const ProgressReportLayout layout = writeProgressReport(data, pdf);
        QCOMPARE(pdfPages(pdf), layout.pages);
        QCOMPARE(layout.pages, 2);

        // The table: one row per session of the subject, oldest first, none of another's.
        const QString text = pdfText(pdf, true);
        QVERIFY(text.contains(QStringLiteral("Progress of subject P-0100")));
        // The start in the locale's short date ("12/17/26", "17/12/2026", "17 Dec 2026").
        const QRegularExpression row(
            QStringLiteral("^\\s*(\\d+)\\s+\\d{1,4}[/.\\- ]\\w+[/.\\- ]\\d{2,4}"),
            QRegularExpression::MultilineOption);
        std::vector<std::int64_t> listed;
        for (auto it = row.globalMatch(text); it.hasNext();)
            listed.push_back(it.next().captured(1).toLongLong());
        QCOMPARE(listed, mine);
        QVERIFY(std::find(listed.begin(), listed.end(), other) == listed.end());
        const QString flowing = pdfText(pdf).simplified();  // wrapped cells joined
        QVERIFY(flowing.contains(QStringLiteral("session %1 (v1)").arg(mine[0])));
        QVERIFY(flowing.contains(QStringLiteral("session %1 (v2)").arg(mine[1])));
        QVERIFY(flowing.contains(QStringLiteral("3 sessions, 2 of them started from learned")));
        // Stored RMS error after 10 s, as stored.
        const auto m = nlohmann::json::parse(*data.sessions[2].session.metrics_json);
        QVERIFY(text.contains(degrees(m["rms_error_after_10s"][1].get<double>())));

        // The three trend plots are drawn.
        constexpr int kDpi = 100;
        const QImage page = pdfPage(pdf, layout.trends_page, kDpi);
        for (const QRectF& frame : layout.trend_frames) {
            QVERIFY(colouredPixels(page, scaled(frame, kDpi)) > 30);
        }
    }

    void unknownSessionOrSubjectIsAClearError() {
        ReportFixture f;
        f.addSubject("P-0001");
        try {
            report::loadSessionReportData(f.database(), 77);
            QFAIL("an unknown session was loaded");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString(e.what()).contains(QStringLiteral("no session with id 77")), e.what());
        }
        try {
            report::loadProgressReportData(f.database(), "P-9999");
            QFAIL("an unknown subject was loaded");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString(e.what()).contains(QStringLiteral("no subject with code 'P-9999'")),
                     e.what());
        }
    }

    // verifies: RC-41
    void unwritablePathLeavesNoFile() {
        ReportFixture f;
        f.addSubject("P-0001");
        const auto data = report::loadSessionReportData(f.database(), f.record("P-0001", 2.0));
        const QString missing = f.path(QStringLiteral("no-such-folder/report.pdf"));
        try {
            writeSessionReport(data, missing);
            QFAIL("wrote into a folder that does not exist");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString(e.what()).contains(missing), e.what());
        }
        QVERIFY(!QFileInfo::exists(QFileInfo(missing).path()));
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, writeSessionReport(data, f.dir()));
        const auto progress = report::loadProgressReportData(f.database(), "P-0001");
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, writeProgressReport(progress, missing));
        for (const QString& name : filesIn(f.dir())) {
            QVERIFY2(name.startsWith(QStringLiteral("r.sqlite")), qPrintable(name));
        }
    }

    // verifies: RC-41
    void unfinishedSessionsAreMarked() {
        ReportFixture f;
        f.addSubject("P-0003");
        const auto full = f.record("P-0003", 6.0);
        const auto aborted = f.record("P-0003", 6.0, false, {"estop@2"});
        // The approach (2946 samples from the paper's rest posture) and 2.5 s of exercise.
        const auto cut = f.interrupted(full, 5500);

        const auto a = report::loadSessionReportData(f.database(), aborted);
        QVERIFY(a.session.status == db::SessionStatus::Aborted);
        writeSessionReport(a, f.path(QStringLiteral("aborted.pdf")));
        const QString at = pdfText(f.path(QStringLiteral("aborted.pdf"))).simplified();
        QVERIFY2(at.contains(QStringLiteral("Session %1 · P-0003 · aborted").arg(aborted)),
                 qPrintable(at.left(500)));
        QVERIFY(at.contains(QStringLiteral("ABORTED: the session was stopped before its end")));
        QVERIFY(at.contains(QStringLiteral("Emergency stop")));

        const auto i = report::loadSessionReportData(f.database(), cut);
        QVERIFY(i.session.status == db::SessionStatus::Interrupted);
        QCOMPARE(i.log.figures.samples, 5500);
        const QString pdf = f.path(QStringLiteral("interrupted.pdf"));
        const auto layout = writeSessionReport(i, pdf);
        const QString it = pdfText(pdf).simplified();
        QVERIFY2(
            it.contains(QStringLiteral("INTERRUPTED: the program ended before the session did")),
            qPrintable(it.left(800)));
        // What was recorded as History says it: every sample, over the log's whole span.
        QVERIFY2(it.contains(QStringLiteral("what was recorded: %1")
                                 .arg(SessionText::recorded(
                                     5500, i.log.series.t_last - i.log.series.t_first))),
                 qPrintable(it.left(800)));
        // No metrics were stored: the figures come from the log, marked as such.
        QVERIFY(it.contains(QStringLiteral("* from the recorded log")));
        double sq = 0.0;
        int n = 0;
        for (const auto& s : db::TelemetryLogReader(f.database().connection()).readAll(cut)) {
            if (s.state != SessionState::Running) continue;
            sq += (s.q_des[0] - s.q[0]) * (s.q_des[0] - s.q[0]);
            ++n;
        }
        QVERIFY(n > 2000);
        const QString rms = degrees(std::sqrt(sq / n)) + QStringLiteral(" *");
        QVERIFY2(it.contains(rms), qPrintable(rms));
        // What was recorded is plotted.
        const QImage page = pdfPage(pdf, layout.plot_pages[ShoulderAngle], 100);
        QVERIFY(colouredPixels(page, scaled(layout.plot_frames[ShoulderAngle], 100)) > 40);
    }
};

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    exo::ui::test::ReportTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_reports.moc"
