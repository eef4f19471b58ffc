#pragma once
// The station checked before the patient (issue 27): at login and on demand, before any
// session. A 10 s bare loop set up as a session's thread (core/runtime/bare_loop.h, the
// `timing-baseline` loop) for the machine's wake-up latency and stalls, graded against the
// config's safety.stall_warning and max_control_gap; whether real-time scheduling and the
// memory lock are in effect, and what to do when not; and, with a CAN backend, the
// interface's state and bitrate (can_station_check.h) and the drives' presence. What it finds
// is told in plain words with the figures; it never refuses a session. One copy: the CLI's
// `station check` and the GUI's Device page call it; the result is kept per station
// (db/station_check_repository.h).
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/runtime/bare_loop.h"
#include "hal/hardware_backend.h"
#include "services/station/can_station_check.h"
#include "services/station/station_findings.h"

namespace exo::services {

inline constexpr double kStationCheckSeconds = 10.0;

struct StationCheckOptions {
    double duration = kStationCheckSeconds;
    std::string backend;      // "", "sim": no CAN part; "can-emulated" or "can:IFACE"
    std::string drives_path;  // CAN: the drives' config (default: the plant's)
    std::string config_path;  // the limits, the period and the priority (default: built in)
    // The bench the caller holds (the GUI's can-emulated): its drives are asked, not a new one's.
    std::shared_ptr<hal::HardwareBackend> station_backend;
    // For tests: the bare loop's thread held `stall_hold_s` at `stall_at_s` (--inject stall:MS@S).
    double stall_at_s = -1.0;
    double stall_hold_s = 0.0;
    const std::atomic<bool>* cancel = nullptr;  // set: the loop ends early (the window closes)
};

struct StationCheckResult {
    std::string station;
    std::string checked_at;  // UTC, ISO 8601
    std::string backend;
    double duration_s = 0.0;
    BareLoopResult loop;
    double stall_warning_s = 0.0;
    double max_control_gap_s = 0.0;
    std::optional<CanCheck> can;
    std::vector<Finding> findings;

    double wakeupP99Us() const noexcept { return loop.wakeup_latency_us.p99; }
    double longestGapMs() const noexcept { return loop.gaps.longest_gap_s * 1e3; }
    // No gap past safety.stall_warning.
    bool timingOk() const noexcept { return loop.gaps.longest_gap_s <= stall_warning_s; }
    bool ok() const noexcept { return findings.empty(); }
    // Top-level `timing` {wakeup_p99_us, longest_gap_ms, ok, ...}, `realtime` {scheduling,
    // memory_locked, ...}, `can` (null without a CAN backend), `findings`, `ok`.
    nlohmann::json toJson() const;
};

// Blocks for about `duration` (on a thread of its own for the loop). Throws
// std::invalid_argument for a bad option or config; the CAN part's failures are findings.
StationCheckResult runStationCheck(const StationCheckOptions& options);
// The options alone (before a database is opened): throws std::invalid_argument as above.
void checkStationOptions(const StationCheckOptions& options);

// "stall:MS@S" into the options; throws std::invalid_argument with the form expected.
void parseStationInjection(const std::string& text, StationCheckOptions& options);

}  // namespace exo::services
