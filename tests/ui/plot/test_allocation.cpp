// Once built and warmed, feeding a series and reducing it to columns allocate nothing.
#include <QTest>
#include <cmath>
#include <vector>

#include "tests/support/allocation_counter.h"
#include "ui/plot/series_data.h"

namespace exo::ui::test {

class AllocationTest : public QObject {
    Q_OBJECT

  private slots:
    void feedingAndReducingAllocateNothing() {
        SeriesData data;  // 60 s ring, 2 h history
        std::vector<ColumnStats> columns(800);
        std::vector<report::Sample> batch(33);
        double t = 0.0;
        exo::test::resetAllocationCount();
        exo::test::countAllocations(true);
        for (int frame = 0; frame < 3000; ++frame) {  // 99 s: both rings wrap or fill
            for (report::Sample& s : batch) {
                s = report::Sample{t, std::sin(t)};
                t += 0.001;
            }
            data.append(batch);
            data.reduce(t - 10.0, t, columns);
        }
        exo::test::countAllocations(false);
        QCOMPARE(exo::test::allocationCount(), 0L);
        QVERIFY(!columns.back().empty());
    }
};

}  // namespace exo::ui::test

QTEST_APPLESS_MAIN(exo::ui::test::AllocationTest)
#include "test_allocation.moc"
