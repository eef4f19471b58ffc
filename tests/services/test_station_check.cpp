// The station checked before the patient (issue 27): the bare loop graded against the
// session's limits, the JSON's top-level keys, a stall injected into the loop (not waited
// for), and the result kept per station with its date.
#include <cstdio>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "db/database.h"
#include "services/station/station_check.h"
#include "services/station/station_check_record.h"

namespace exo::services {
namespace {

bool has(const std::vector<Finding>& findings, StationFinding code) {
    for (const Finding& f : findings) {
        if (f.code == code) return true;
    }
    return false;
}

}  // namespace

// verifies: RC-58
TEST(StationCheck, TheJsonHasTimingRealtimeAndCanAtTheTop) {
    StationCheckOptions o;
    o.duration = 0.3;
    const StationCheckResult r = runStationCheck(o);
    EXPECT_GT(r.loop.cycles, 0u);
    const nlohmann::json j = r.toJson();
    for (const char* key : {"timing", "realtime", "can"}) EXPECT_TRUE(j.contains(key)) << key;
    for (const char* key : {"wakeup_p99_us", "longest_gap_ms", "ok"})
        EXPECT_TRUE(j["timing"].contains(key)) << key;
    EXPECT_TRUE(j["timing"]["ok"].is_boolean());
    EXPECT_TRUE(j["timing"]["wakeup_p99_us"].is_number());
    for (const char* key : {"scheduling", "memory_locked"})
        EXPECT_TRUE(j["realtime"].contains(key)) << key;
    EXPECT_TRUE(j["realtime"]["memory_locked"].is_boolean());
    EXPECT_TRUE(j["can"].is_null());  // no CAN backend
    EXPECT_EQ(j["timing"]["ok"].get<bool>(), r.timingOk());
    // What it found is consistent with what it measured.
    EXPECT_EQ(r.timingOk(),
              !has(r.findings, StationFinding::Stall) && !has(r.findings, StationFinding::LongGap));
    EXPECT_EQ(j["realtime"]["scheduling"] == "SCHED_FIFO", r.loop.setup.fifo());
    EXPECT_EQ(has(r.findings, StationFinding::NoRealtime), !r.loop.setup.fifo());
}

// A 60 ms hold injected into the loop, past the 25 ms safety.max_control_gap: told in plain
// words with the figure, as a finding, the timing not ok; the check still returns.
// verifies: RC-58
TEST(StationCheck, AStallPastTheControlGapLimitIsToldWithItsFigure) {
    StationCheckOptions o;
    o.duration = 0.5;
    parseStationInjection("stall:60@0.1", o);
    const StationCheckResult r = runStationCheck(o);
    EXPECT_FALSE(r.timingOk());
    EXPECT_GE(r.longestGapMs(), 60.0);
    ASSERT_TRUE(has(r.findings, StationFinding::LongGap));
    EXPECT_FALSE(has(r.findings, StationFinding::Stall));  // the worse one only
    for (const Finding& f : r.findings) {
        if (f.code != StationFinding::LongGap) continue;
        EXPECT_GE(f.value, 0.060);
        EXPECT_DOUBLE_EQ(f.limit, r.max_control_gap_s);
        const std::string text = findingText(f);
        EXPECT_NE(text.find("held its control loop for"), std::string::npos) << text;
        EXPECT_NE(text.find("a session may end early"), std::string::npos) << text;
    }
    EXPECT_FALSE(r.ok());
}

TEST(StationCheck, BadOptionsAreRefusedWithTheFormExpected) {
    StationCheckOptions o;
    for (const char* text : {"stall:60", "stall:x@1", "stall:0@1", "nan@1", "stall:60@-1"}) {
        try {
            parseStationInjection(text, o);
            ADD_FAILURE() << text << " accepted";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("stall:MS@SECONDS"), std::string::npos)
                << e.what();
        }
    }
    o.duration = 0.0;
    EXPECT_THROW(runStationCheck(o), std::invalid_argument);
    o.duration = 1.0;
    o.backend = "usb";
    EXPECT_THROW(runStationCheck(o), std::invalid_argument);
}

// Kept per station with its date; the newest comes back with its findings as data.
// verifies: RC-58
TEST(StationCheck, TheResultIsKeptPerStationWithItsDate) {
    const std::string path = ::testing::TempDir() + "station-check.sqlite";
    std::remove(path.c_str());
    db::Database database(path);
    StationCheckOptions o;
    o.duration = 0.2;
    parseStationInjection("stall:40@0.05", o);
    StationCheckResult r = runStationCheck(o);
    r.station = "bench-1";
    storeStationCheck(database.connection(), r, std::nullopt);
    StationCheckResult other = r;
    other.station = "bench-2";
    other.findings.clear();
    storeStationCheck(database.connection(), other, std::nullopt);
    const auto kept = latestStationCheck(database.connection(), "bench-1");
    ASSERT_TRUE(kept.has_value());
    EXPECT_EQ(kept->row.station, "bench-1");
    EXPECT_EQ(kept->row.checked_at, r.checked_at);
    EXPECT_FALSE(kept->row.checked_at.empty());
    EXPECT_FALSE(kept->row.ok);
    EXPECT_NEAR(kept->row.longest_gap_ms, r.longestGapMs(), 1e-9);
    EXPECT_TRUE(has(kept->findings, StationFinding::Stall) ||
                has(kept->findings, StationFinding::LongGap));
    EXPECT_FALSE(latestStationCheck(database.connection(), "bench-3").has_value());
    EXPECT_TRUE(latestStationCheck(database.connection(), "bench-2")->row.ok);
}

}  // namespace exo::services
