#pragma once
// The guest tests' bench: the drives file and session config that both the drive
// emulator (`exorehab-cli drive-emulator`) and the `run --backend can:vcan0` sessions
// take, tuned for software emulation, and the CLI's path in the guest.
#include <cstdlib>
#include <string>

#include "guest_processes.h"

namespace exo::hal::test {

// The drives' watch of the master, as written to the drives file.
inline constexpr int kMasterHeartbeatMs = 10;
inline constexpr int kConsumerTimeoutMs = 50;

inline std::string cliPath() {
    const char* env = std::getenv("EXOREHAB_CLI");
    return env != nullptr ? env : "/guest/exorehab-cli";
}

struct BenchFiles {
    std::string drives;
    std::string config;
};

// What the master and the drives allow before they call a silence a fault.
struct BenchTimeouts {
    int master_heartbeat_ms = kMasterHeartbeatMs;
    int master_heartbeat_timeout_ms = kConsumerTimeoutMs;  // the drives' watch of the master
    int heartbeat_consumer_timeout_ms = 200;               // the master's watch of the drives
    int missing_tpdo_cycles = 20;
    // The session's longest gap between two torque commands: below the drives' watch of
    // the master minus one heartbeat period, or the session is refused.
    double max_control_gap_s = 0.035;
    double max_missed_share = 0.9;  // of any second's deadlines
};

// Software emulation wakes a process in tens of microseconds to milliseconds: the
// master waits up to 20 ms for the TPDOs and by default gives the drives' heartbeats
// 200 ms; the drives' watch of the master keeps its defaults (10 ms, 50 ms).
// Software emulation (one emulated CPU) is slow: a 1 kHz loop there takes the whole
// CPU, and the kernel's real-time throttling then freezes both SCHED_FIFO processes
// for tens of ms at a time. The session runs the PD controller at a 4 ms period
// (both processes take the config: the plant steps one period per SYNC), by default up
// to 90 % of the deadlines of any second may be missed, the longest gap between two commands is
// max_control_gap_s and the application's watchdog gets 3 s. None of this is what the
// tests are about. `name` keeps each test's files apart.
inline BenchFiles writeBenchFiles(const std::string& dir, const std::string& name,
                                  const BenchTimeouts& t = {}) {
    BenchFiles f{dir + "/" + name + "-drives.yaml", dir + "/" + name + "-config.yaml"};
    writeFile(f.drives, "drives:\n  tpdo_wait_s: 0.02\n  missing_tpdo_cycles: " +
                            std::to_string(t.missing_tpdo_cycles) +
                            "\n  sdo_timeout_s: 0.5\n  heartbeat_consumer_timeout_ms: " +
                            std::to_string(t.heartbeat_consumer_timeout_ms) +
                            "\n  master_heartbeat_ms: " + std::to_string(t.master_heartbeat_ms) +
                            "\n  master_heartbeat_timeout_ms: " +
                            std::to_string(t.master_heartbeat_timeout_ms) + "\n");
    writeFile(f.config, "session:\n  period: 0.004\nsafety:\n  max_control_gap: " +
                            std::to_string(t.max_control_gap_s) + "\n  max_missed_share: " +
                            std::to_string(t.max_missed_share) + "\n  watchdog_timeout: 3.0\n");
    return f;
}

}  // namespace exo::hal::test
