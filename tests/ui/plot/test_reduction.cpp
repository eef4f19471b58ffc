// The reduction to first/min/max/last per pixel column, from the ring and the history.
#include <QTest>
#include <cmath>
#include <vector>

#include "tests/ui/plot/plot_tests.h"
#include "ui/plot/series_data.h"

namespace exo::ui::test {

class ReductionTest : public QObject {
    Q_OBJECT

  private slots:
    void aOneSampleSpikeSurvives() {
        SeriesData data(SeriesCapacity{2000, 0, 0.1});
        for (int i = 0; i < 1000; ++i) data.append(i * 0.001, i == 503 ? 5.0 : 0.0);
        std::vector<ColumnStats> columns(10);
        data.reduce(0.0, 1.0, columns);
        int total = 0;
        for (std::size_t c = 0; c < columns.size(); ++c) {
            total += columns[c].count;
            QCOMPARE(columns[c].min, 0.0);
            QCOMPARE(columns[c].max, c == 5 ? 5.0 : 0.0);
        }
        QCOMPARE(total, 1000);
    }

    void firstAndLastFollowTheSignal() {
        SeriesData data;
        for (int i = 0; i <= 100; ++i) data.append(i * 0.01, 100.0 - i);  // a falling ramp
        std::vector<ColumnStats> columns(4);
        data.reduce(0.0, 1.0, columns);  // 0.25 s per column
        QCOMPARE(columns[0].first, 100.0);
        QCOMPARE(columns[0].last, 76.0);  // the sample at 0.24 s
        QCOMPARE(columns[1].first, 75.0);
        QCOMPARE(columns[3].last, 0.0);  // the sample at t1 belongs to the last column
        QCOMPARE(columns[3].min, 0.0);
        QCOMPARE(columns[3].max, 25.0);
    }

    void columnsOutsideTheDataStayEmpty() {
        SeriesData data;
        for (int i = 0; i < 100; ++i) data.append(5.0 + i * 0.01, std::sin(i));
        data.append(6.0, qQNaN());  // skipped
        std::vector<ColumnStats> columns(10);
        data.reduce(0.0, 10.0, columns);
        for (std::size_t c = 0; c < columns.size(); ++c) {
            QCOMPARE(columns[c].empty(), c != 5);
        }
        QCOMPARE(columns[5].count, 100);
    }

    void theHistoryServesAWindowBeyondTheRing() {
        // 1 s of full-rate ring, 5 s of session: the whole-session window needs the history.
        SeriesData data(SeriesCapacity{1000, 1000, 0.1});
        for (int i = 0; i < 5000; ++i) data.append(i * 0.001, i == 1234 ? -7.0 : 1.0);
        QCOMPARE(data.firstTime(), 0.0);
        QCOMPARE(data.lastTime(), 4.999);
        std::vector<ColumnStats> columns(50);
        data.reduce(0.0, 5.0, columns);
        for (std::size_t c = 0; c < columns.size(); ++c) {
            QVERIFY2(!columns[c].empty(), qPrintable(QString("column %1 is empty").arg(c)));
            QCOMPARE(columns[c].min, c == 12 ? -7.0 : 1.0);
        }
        // A window the ring covers reads the ring: 1 kHz samples, not 100 ms buckets.
        data.reduce(4.5, 5.0, columns);
        QVERIFY(columns[0].count >= 9);  // a 10 ms column: about 10 samples, not 1 bucket
    }

    void mergingOnlyTheNewSamplesGivesTheSameColumns() {
        SeriesData data(SeriesCapacity{3000, 1000, 0.1});  // 3 s ring: windows pass its end
        std::vector<ColumnStats> full(97);
        std::vector<ColumnStats> merged(97);
        ReductionState state;
        int cycle = 0;
        for (int frame = 0; frame < 400; ++frame) {
            if (frame == 250) data.clear();  // a new session
            if (frame == 250) cycle = 0;
            for (int k = 0; k < 33; ++k, ++cycle) {
                data.append(cycle * 0.001, std::sin(cycle * 0.0137) + (cycle % 97 == 0 ? 3 : 0));
            }
            // The window moves once a second, as a scrolling plot's does; at times 5 s wide.
            const double t1 = std::max(2.0, std::ceil(data.lastTime()));
            const double t0 = t1 - ((frame / 60) % 2 == 0 ? 2.0 : 5.0);
            data.reduce(t0, t1, full);
            data.reduceInto(t0, t1, merged, state);
            for (std::size_t c = 0; c < full.size(); ++c) {
                QCOMPARE(merged[c].count, full[c].count);
                if (full[c].empty()) continue;
                QCOMPARE(merged[c].first, full[c].first);
                QCOMPARE(merged[c].min, full[c].min);
                QCOMPARE(merged[c].max, full[c].max);
                QCOMPARE(merged[c].last, full[c].last);
            }
        }
    }

    void aStaticSeriesHoldsExactlyItsPoints() {
        std::vector<report::Sample> points;
        for (int i = 0; i <= 300; ++i) points.push_back({i * 0.1, std::sin(i * 0.1)});
        const SeriesData data = SeriesData::fromPoints(points);
        QCOMPARE(data.recent().size(), points.size());
        QCOMPARE(data.lastTime(), 30.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SeriesData::fromPoints({}));
        const std::vector<report::Sample> back = {{1.0, 0.0}, {2.0, 0.0}, {1.5, 0.0}};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SeriesData::fromPoints(back));
    }
};

int runReductionTests(int argc, char** argv) {
    ReductionTest t;
    return QTest::qExec(&t, argc, argv);
}

}  // namespace exo::ui::test

#include "test_reduction.moc"
