// Timing faults in time: one stall is one gap, graded; the missed share over any 1 s.
#include <gtest/gtest.h>

#include "core/runtime/control_timing.h"

namespace exo {
namespace {

using Gap = ControlTimingMonitor::Gap;

SafetyLimits defaults() { return SafetyLimits{}; }

// verifies: RC-12
TEST(ControlTiming, GapsAreGradedByTheirLength) {
    ControlTimingMonitor m(defaults(), 0.001);
    EXPECT_EQ(m.onGap(0.0011), Gap::Normal);
    EXPECT_EQ(m.onGap(0.0049), Gap::Normal);
    EXPECT_EQ(m.onGap(0.015), Gap::Stall);
    EXPECT_EQ(m.onGap(0.024), Gap::Stall);
    EXPECT_EQ(m.onGap(0.031), Gap::Long);
    EXPECT_EQ(m.onGap(0.012), Gap::Stall);
    EXPECT_EQ(m.onGap(0.026), Gap::SecondLong);
    const ControlTimingFigures& f = m.figures();
    EXPECT_EQ(f.stalls, 5u);
    EXPECT_EQ(f.long_gaps, 2u);
    EXPECT_DOUBLE_EQ(f.longest_gap_s, 0.031);
    // <1, 1-2, 2-5, 5-10, 10-20, 20-50, >=50 ms
    const std::array<std::uint64_t, 7> expected{0, 1, 1, 0, 2, 3, 0};
    EXPECT_EQ(f.gap_histogram, expected);
}

// verifies: RC-12
TEST(ControlTiming, OneLongStallIsOneGapHoweverManyDeadlinesItSkipped) {
    ControlTimingMonitor m(defaults(), 0.001);
    // 14 ms: today's "14 consecutive overruns" abort. Now one warning, and 14 of 1000 missed.
    for (int k = 0; k < 500; ++k) EXPECT_FALSE(m.onDeadlines(1, 0));
    EXPECT_FALSE(m.onDeadlines(15, 15));
    EXPECT_EQ(m.onGap(0.015), Gap::Stall);
    EXPECT_NEAR(m.missedShare(), 0.015, 1e-12);
}

// verifies: RC-12
TEST(ControlTiming, RepeatedShortStallsTripTheMissedShare) {
    // A 3 ms stall every 5 ms: no gap reaches the 5 ms warning, but 3 deadlines in 5 are
    // missed: the rate is lost.
    ControlTimingMonitor m(defaults(), 0.001);
    bool tripped = false;
    int deadlines = 0;
    while (!tripped && deadlines < 2000) {
        EXPECT_EQ(m.onGap(0.004), Gap::Normal);
        tripped = m.onDeadlines(3, 3);  // woke 3 ms late: 2 skipped + the late one
        deadlines += 3;
        for (int i = 0; i < 2 && !tripped; ++i) {
            tripped = m.onDeadlines(1, 0);
            ++deadlines;
        }
    }
    EXPECT_TRUE(tripped);
    // More than 200 of the last 1000 deadlines: after about 1/3 s.
    EXPECT_GT(deadlines, 300);
    EXPECT_LT(deadlines, 400);
    EXPECT_EQ(m.figures().stalls, 0u);
}

// verifies: RC-12
TEST(ControlTiming, TheWindowForgetsWhatIsOlderThanOneSecond) {
    ControlTimingMonitor m(defaults(), 0.001);
    EXPECT_FALSE(m.onDeadlines(150, 150));  // 15 % in one go
    for (int k = 0; k < 999; ++k) m.onDeadlines(1, 0);
    EXPECT_GT(m.missedShare(), 0.0);
    m.onDeadlines(1, 0);
    EXPECT_EQ(m.missedShare(), 0.0);
    // A stall longer than the window fills it: 100 % missed.
    EXPECT_TRUE(m.onDeadlines(3000, 3000));
    EXPECT_DOUBLE_EQ(m.missedShare(), 1.0);
}

}  // namespace
}  // namespace exo
