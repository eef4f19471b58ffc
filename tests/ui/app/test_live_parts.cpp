// Qt Test tests of the Session page's live parts on their own, fed by hand (no session, no
// database): each part of the state bar says only what the state it describes says, and the
// weights plot after an e-stop ends at the stop, marked, not drawn down to zero.
#include <QApplication>
#include <QLabel>
#include <QTest>

#include "services/report/session_series.h"
#include "ui/app/session/session_clock.h"
#include "ui/app/session/session_plots.h"
#include "ui/app/session/session_state_bar.h"
#include "ui/app/window/translation.h"
#include "ui/plot/plot_widget.h"

namespace exo::ui::test {

class LivePartsTests : public QObject {
    Q_OBJECT
  private slots:
    void theApproachsTimeGoesWithTheApproach();
    void thePausesTimeGoesWithThePause();
    void anUnrecordedSessionIsANewOne();
    void theClockLeavesTheApproachWhenTheExerciseRuns();
    void theWeightsPlotHoldsAndSaysStoppedAfterAnEStop();
    void theStoredWeightsPlotEndsAtTheEStopToo();
};

namespace {

TelemetrySample sample(double t, SessionState state, double w_norm, std::uint32_t flags = 0) {
    TelemetrySample s;
    s.t = t;
    s.state = state;
    s.w_norm = w_norm;
    s.s_norm = 0.05;
    s.flags = flags;
    return s;
}

}  // namespace

void LivePartsTests::theApproachsTimeGoesWithTheApproach() {
    SessionStateBar bar;
    bar.setState(SessionState::Approaching);
    bar.setTimes(0.0, 5.0, 0.0, 3.0);
    QVERIFY2(bar.timesShown().contains(QStringLiteral("to the start position 00:03")),
             qPrintable(bar.timesShown()));
    // A clock a sample behind the state still holds the approach's time: the bar drops it.
    for (const SessionState s : {SessionState::Running, SessionState::Paused,
                                 SessionState::Stopping, SessionState::Aborted}) {
        bar.setState(s);
        bar.setTimes(1.0, 5.0, 0.0, 3.0);
        QVERIFY2(!bar.timesShown().contains(QStringLiteral("start position")),
                 qPrintable(bar.stateKey() + QStringLiteral(": ") + bar.timesShown()));
    }
}

void LivePartsTests::thePausesTimeGoesWithThePause() {
    SessionStateBar bar;
    bar.setState(SessionState::Paused);
    bar.setTimes(2.0, 5.0, 0.0, 0.0, 4.0);
    QVERIFY2(bar.timesShown().endsWith(QStringLiteral("paused for 00:04")),
             qPrintable(bar.timesShown()));
    bar.setState(SessionState::Running);
    bar.setTimes(2.0, 5.0, 0.0, 0.0, 4.0);
    QCOMPARE(bar.timesShown(), QStringLiteral("00:02 / 00:05 (00:03 left)"));
}

void LivePartsTests::anUnrecordedSessionIsANewOne() {
    SessionStateBar bar;
    auto* id = bar.findChild<QLabel*>(QStringLiteral("sessionIdLabel"));
    QVERIFY(id != nullptr);
    QCOMPARE(id->text(), QStringLiteral("new session"));
    bar.setSessionId(3);
    QCOMPARE(id->text(), QStringLiteral("session #3"));
    bar.reset();  // after three sessions, idle again: not "no session yet"
    QCOMPARE(id->text(), QStringLiteral("new session"));
    auto* warm = bar.findChild<QLabel*>(QStringLiteral("sessionWarmStartLabel"));
    QVERIFY(warm != nullptr);
    bar.setWarmStart(QStringLiteral("v1 of session #3"));
    QCOMPARE(warm->text(), QStringLiteral("warm start: v1 of session #3"));
}

void LivePartsTests::theClockLeavesTheApproachWhenTheExerciseRuns() {
    SessionClock clock;
    clock.reset(5.0);
    clock.add(sample(0.0, SessionState::Approaching, 0.0));
    clock.add(sample(2.0, SessionState::Approaching, 0.0));
    QCOMPARE(clock.approach(), 2.0);
    clock.add(sample(2.5, SessionState::Running, 0.0));
    QCOMPARE(clock.approach(), 0.0);
    clock.add(sample(3.0, SessionState::Paused, 0.0));
    QCOMPARE(clock.approach(), 0.0);
}

void LivePartsTests::theWeightsPlotHoldsAndSaysStoppedAfterAnEStop() {
    SessionPlots plots;
    plots.setView(PlotView::Engineering);  // the therapist's view has no weights plot
    plots.begin(0.2);
    for (int i = 0; i < 10; ++i)
        plots.append(sample(0.001 * i, SessionState::Running, 1.5 + 0.01 * i));
    const auto& w = plots.channel(report::SessionChannel::WNorm);
    const double before = w.recent().newest().value;
    QVERIFY(!plots.stopped());
    // The e-stop's cycle: the controller did not run, its outputs are zeros.
    plots.append(sample(0.010, SessionState::Aborted, 0.0, kFlagSafeState));
    plots.append(sample(0.011, SessionState::Aborted, 0.0, kFlagSafeState));
    QVERIFY(plots.stopped());
    QCOMPARE(w.recent().newest().value, before);
    QCOMPARE(w.recent().size(), std::size_t{10});
    // The applied torque is truly zero: drawn as such.
    QCOMPARE(plots.channel(report::SessionChannel::TorqueShoulder).recent().newest().t, 0.011);
    const QString title = plots.plotWidget()->canvas(WNorm).title();
    QVERIFY2(title.endsWith(QStringLiteral(": stopped")), qPrintable(title));
    // Switched to the therapist's view and back, the mark stays.
    plots.setView(PlotView::Therapist);
    QCOMPARE(plots.plotWidget()->canvasCount(), plotCount(PlotView::Therapist));
    plots.setView(PlotView::Engineering);
    QVERIFY(plots.plotWidget()->canvas(WNorm).title().endsWith(QStringLiteral(": stopped")));
    // A new session starts unmarked.
    plots.begin(0.2);
    QVERIFY(!plots.stopped());
    QVERIFY2(!plots.plotWidget()->canvas(WNorm).title().contains(QStringLiteral("stopped")),
             qPrintable(plots.plotWidget()->canvas(WNorm).title()));
}

// History and the PDF draw the stored log the same way.
void LivePartsTests::theStoredWeightsPlotEndsAtTheEStopToo() {
    std::vector<TelemetrySample> log;
    for (int i = 0; i < 100; ++i) log.push_back(sample(0.001 * i, SessionState::Running, 1.5));
    for (int i = 100; i < 120; ++i)
        log.push_back(sample(0.001 * i, SessionState::Aborted, 0.0, kFlagSafeState));
    report::SessionSeriesDecimator decimator;
    decimator.add(log);
    const report::SessionSeries series = decimator.finish(7);
    QVERIFY(series.controller_stopped_at.has_value());
    QCOMPARE(*series.controller_stopped_at, 0.1);
    const auto& w = series.channel(report::SessionChannel::WNorm);
    QVERIFY(!w.empty());
    for (const report::Sample& p : w) QCOMPARE(p.value, 1.5);  // never drawn down to zero
    QVERIFY(w.back().t < 0.1);
    QVERIFY(series.channel(report::SessionChannel::TorqueShoulder).back().t >= 0.1);  // drawn

    const SessionPlotData data(series);
    PlotCanvas stopped;
    setUpSessionPlot(stopped, WNorm, data, 0.2);
    QVERIFY2(stopped.title().endsWith(QStringLiteral(": stopped")), qPrintable(stopped.title()));
    PlotCanvas torque;
    setUpSessionPlot(torque, ShoulderTorque, data, 0.2);
    QVERIFY2(!torque.title().contains(QStringLiteral("stopped")), qPrintable(torque.title()));
}

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    exo::ui::installTranslation(app, QStringLiteral("en"));
    exo::ui::test::LivePartsTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_live_parts.moc"
