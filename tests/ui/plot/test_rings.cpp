// The fixed rings: wrap-around, window extraction, the decimated history.
#include <QTest>
#include <stdexcept>
#include <vector>

#include "tests/ui/plot/plot_tests.h"
#include "ui/plot/bucket_history.h"
#include "ui/plot/sample_ring.h"

namespace exo::ui::test {

class RingTest : public QObject {
    Q_OBJECT

  private slots:
    void wrapsAroundKeepingTheNewest() {
        SampleRing ring(5);
        for (int i = 0; i < 8; ++i) ring.push(i, 10.0 * i);
        QCOMPARE(ring.size(), std::size_t{5});
        QCOMPARE(ring.oldest().t, 3.0);
        QCOMPARE(ring.newest().t, 7.0);
        for (std::size_t i = 0; i < ring.size(); ++i) {
            QCOMPARE(ring[i].t, 3.0 + static_cast<double>(i));
            QCOMPARE(ring[i].value, 10.0 * (3.0 + static_cast<double>(i)));
        }
    }

    // The ring grows into its reserve; clear() reuses the slots already written, partly grown
    // or wrapped, and the contents read back as pushed.
    void reusesItsSlotsAfterAClear() {
        SampleRing ring(6);
        for (int i = 0; i < 4; ++i) ring.push(i, i);  // partly grown
        ring.clear();
        QVERIFY(ring.empty());
        for (int i = 0; i < 5; ++i) ring.push(10 + i, 100 + i);  // past the slots written
        QCOMPARE(ring.size(), std::size_t{5});
        for (std::size_t i = 0; i < ring.size(); ++i) {
            QCOMPARE(ring[i].t, 10.0 + static_cast<double>(i));
        }
        for (int i = 5; i < 9; ++i) ring.push(10 + i, 100 + i);  // wraps
        ring.clear();
        for (int i = 0; i < 3; ++i) ring.push(30 + i, i);
        QCOMPARE(ring.oldest().t, 30.0);
        QCOMPARE(ring.newest().t, 32.0);
        std::vector<double> seen;
        ring.forEachInWindow(0.0, 100.0, [&](const report::Sample& s) { seen.push_back(s.t); });
        QCOMPARE(seen, (std::vector<double>{30.0, 31.0, 32.0}));
    }

    void extractsAWindowAcrossTheWrap() {
        SampleRing ring(50);
        for (int i = 0; i < 100; ++i) ring.push(i * 0.01, i);  // the ring holds 0.50 .. 0.99
        std::vector<double> seen;
        ring.forEachInWindow(0.595, 0.705,
                             [&](const report::Sample& s) { seen.push_back(s.value); });
        QCOMPARE(seen.size(), std::size_t{11});
        QCOMPARE(seen.front(), 60.0);
        QCOMPARE(seen.back(), 70.0);
        for (std::size_t i = 1; i < seen.size(); ++i) QCOMPARE(seen[i], seen[i - 1] + 1.0);

        seen.clear();  // a window reaching before the oldest sample starts at the oldest
        ring.forEachInWindow(0.0, 0.525, [&](const report::Sample& s) { seen.push_back(s.value); });
        QCOMPARE(seen.size(), std::size_t{3});
        QCOMPARE(seen.front(), 50.0);
        QCOMPARE(ring.lowerBound(2.0), ring.size());
    }

    void refusesTimesGoingBack() {
        SampleRing ring(4);
        ring.push(1.0, 0.0);
        ring.push(1.0, 0.0);  // equal times are allowed
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ring.push(0.5, 0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ring.push(qQNaN(), 0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SampleRing(0));
        ring.clear();
        ring.push(0.0, 1.0);  // a new session after clear()
        QCOMPARE(ring.size(), std::size_t{1});
    }

    void historyKeepsFirstMinMaxLastPerBucket() {
        BucketHistory history(100, 0.1);
        for (int i = 0; i < 1000; ++i) {
            const double v = (i == 437) ? 9.0 : (i == 612 ? -4.0 : i * 0.001);
            history.push(i * 0.001, v);
        }
        QCOMPARE(history.size(), std::size_t{10});
        const Bucket& b4 = history[4];  // 0.4 .. 0.5 s holds the spike at 0.437
        QCOMPARE(b4.t0, 0.4);
        QCOMPARE(b4.max, 9.0F);
        QCOMPARE(b4.first, 0.4F);
        QCOMPARE(b4.last, 0.499F);
        QCOMPARE(history[6].min, -4.0F);
        QCOMPARE(history[5].max, 0.599F);
    }

    void historyWrapsAndSkipsNonFinite() {
        BucketHistory history(3, 1.0);
        for (int i = 0; i < 50; ++i) history.push(i * 0.1, i == 42 ? qQNaN() : 1.0);
        QCOMPARE(history.size(), std::size_t{3});
        QCOMPARE(history[0].t0, 2.0);
        QCOMPARE(history[2].t0, 4.0);
        QCOMPARE(history[2].max, 1.0F);  // the NaN at 4.2 s left no trace
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, BucketHistory(3, 0.0));
    }
};

int runRingTests(int argc, char** argv) {
    RingTest t;
    return QTest::qExec(&t, argc, argv);
}

}  // namespace exo::ui::test

#include "test_rings.moc"
