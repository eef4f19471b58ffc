// Nice ranges, the y auto-range's hysteresis and the time axis' steps.
#include <QTest>

#include "tests/ui/plot/plot_tests.h"
#include "ui/plot/axis_range.h"
#include "ui/plot/time_window.h"

namespace exo::ui::test {

class AxisTest : public QObject {
    Q_OBJECT

  private slots:
    void niceRangesCoverTheDataWithNiceSteps() {
        const AxisRange a = niceRange(0.0, 9.3, 4, 1e-3);
        QCOMPARE(a.lo, 0.0);
        QCOMPARE(a.hi, 10.0);
        QCOMPARE(a.step, 2.5);
        const AxisRange b = niceRange(-1.2, 1.3, 4, 1e-3);
        QCOMPARE(b.lo, -2.0);
        QCOMPARE(b.hi, 2.0);
        const AxisRange c = niceRange(3.0, 3.0, 4, 1.0);  // widened to the minimum span
        QVERIFY(c.lo <= 2.5 && c.hi >= 3.5);
        QCOMPARE(decimalsForStep(2.5), 1);
        QCOMPARE(decimalsForStep(5.0), 0);
        QCOMPARE(decimalsForStep(0.25), 2);
    }

    void growsAtOnceWithHeadroom() {
        AutoRange r;
        r.update(0.0, 1.0, 0.0);
        const AxisRange first = r.range();
        QVERIFY(first.lo <= 0.0 && first.hi >= 1.0);
        r.update(0.0, 5.0, 0.033);  // the next frame: no waiting
        QVERIFY(r.range().hi > 5.0);
        QVERIFY(r.range().contains(0.0));
    }

    void shrinksOnlyAfterTheHoldTime() {
        AutoRange r;  // holds 3 s, shrinks below 40 % use
        r.update(-10.0, 10.0, 0.0);
        const AxisRange wide = r.range();
        double t = 0.1;
        for (; t < 2.95; t += 0.1) {
            r.update(-1.0, 1.0, t);
            QCOMPARE(r.range(), wide);
        }
        r.update(-1.0, 1.0, 3.2);
        QVERIFY(r.range().span() < wide.span());
        QVERIFY(r.range().contains(-1.0) && r.range().contains(1.0));
    }

    void wideDataInBetweenRestartsTheHold() {
        AutoRange r;
        r.update(-10.0, 10.0, 0.0);
        const AxisRange wide = r.range();
        r.update(-1.0, 1.0, 0.5);
        r.update(-9.0, 9.0, 2.5);  // uses the range again
        r.update(-1.0, 1.0, 3.0);
        r.update(-1.0, 1.0, 5.9);
        QCOMPARE(r.range(), wide);  // 2.9 s since the hold restarted
        r.update(-1.0, 1.0, 6.1);
        QVERIFY(r.range().span() < wide.span());
    }

    void theTimeAxisScrollsInWholeSteps() {
        TimeWindowSettings s;                                // 10 s window, 1 s steps
        QCOMPARE(timeWindowFor(s, true, 0.0, 0.5).t0, 0.0);  // the start: [0, 10]
        QCOMPARE(timeWindowFor(s, true, 0.0, 12.3).t1, 13.0);
        QCOMPARE(timeWindowFor(s, true, 0.0, 12.9), timeWindowFor(s, true, 0.0, 12.3));
        QCOMPARE(timeWindowFor(s, true, 0.0, 13.01).t0, 4.0);
        QCOMPARE(timeWindowFor(s, true, 0.0, 13.01).tickStep, 2.0);
        QCOMPARE(timeWindowFor(s, false, 0.0, 0.0).t1, 10.0);
    }

    void theWholeSessionGrowsInNiceSteps() {
        TimeWindowSettings s;
        s.mode = TimeMode::WholeSession;
        const TimeWindow a = timeWindowFor(s, true, 0.0, 37.0);
        QCOMPARE(a.t0, 0.0);
        QCOMPARE(a.t1, 40.0);
        QCOMPARE(timeWindowFor(s, true, 0.0, 39.0), a);
        const TimeWindow hour = timeWindowFor(s, true, 0.0, 3500.0);
        QVERIFY(hour.inMinutes);
        QCOMPARE(hour.t1, 3600.0);  // 60 min, 12 min a tick
        s.mode = TimeMode::Fixed;
        s.fixedT0 = 0.0;
        s.fixedT1 = 30.0;
        QCOMPARE(timeWindowFor(s, false, 0.0, 0.0).tickStep, 6.0);
        s.fixedT1 = 9.0;  // a 5 s session and its return to rest: 6 ticks of 1.5 s, not 1.8 s
        const TimeWindow nine = timeWindowFor(s, false, 0.0, 0.0);
        QCOMPARE(nine.t1, 9.0);
        QCOMPARE(nine.tickStep, 1.5);
        QCOMPARE(nine.intervals, 6);
        s.fixedT1 = 606.0;  // a 10.1 min session: 10.5 min in 7 ticks of 1.5 min, not 12.5 min
        const TimeWindow ten = timeWindowFor(s, false, 0.0, 0.0);
        QVERIFY(ten.inMinutes);
        QCOMPARE(ten.t1, 630.0);
        QCOMPARE(ten.intervals, 7);
        s.fixedT1 = 44.002;  // the paper's 40 s and the return to rest: 48 s in 6 ticks of 8 s
        QCOMPARE(timeWindowFor(s, false, 0.0, 0.0).t1, 48.0);
        s.fixedT1 = 9.0;
        s.fixedExact = true;  // e.g. sessions 1..n at x = 1..n
        QCOMPARE(timeWindowFor(s, false, 0.0, 0.0).tickStep, 1.8);
    }

    void aNormNeverGoesBelowZero() {
        AutoRange::Settings settings;
        settings.minimumSpan = 0.1;
        AutoRange plain(settings);
        QVERIFY(plain.update(0.0, 0.02, 0.0).lo < 0.0);  // widened around the data
        settings.nonNegative = true;
        AutoRange norm(settings);
        const AxisRange r = norm.update(0.0, 0.02, 0.0);
        QCOMPARE(r.lo, 0.0);
        QVERIFY(r.hi >= 0.02);
        QVERIFY(norm.update(0.5, 3.0, 1.0).lo >= 0.0);
        QVERIFY(norm.update(-1.0, 1.0, 2.0).lo < 0.0);  // a negative value is still shown
    }
};

int runAxisTests(int argc, char** argv) {
    AxisTest t;
    return QTest::qExec(&t, argc, argv);
}

}  // namespace exo::ui::test

#include "test_axes.moc"
