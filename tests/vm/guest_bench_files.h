#pragma once
// The guest tests' bench: the drives file and session config that both the drive
// emulator (`exorehab-cli drive-emulator`) and the `run --backend can:vcan0` sessions
// take, tuned for software emulation, and the CLI's path in the guest.
#include <cstdlib>
#include <string>
#include <vector>

#include "guest_processes.h"

namespace exo::hal::test {

// The drives' watch of the master, as written to the drives file.
inline constexpr int kMasterHeartbeatMs = 10;
inline constexpr int kConsumerTimeoutMs = 50;

// Where the emulated arm is when the drive emulator powers up (--power-on-posture), and where
// the drives file homes it ("current-position": a jig holds it there): the drives count from 0
// at power-on, so a session needs them homed (homeBench()). The arm hangs: the direction check's
// pushes, with no gravity compensation, then move it the same either way (at the rest posture
// the forearm falls faster than the commissioning's limit), and leave it a few
// hundredths of a rad from there, which the homing in place takes for its home; none of these
// tests looks at that. The VM tests are not about homing (tests/hal's homing tests are).
// Nobody in the device, as commissioning requires: the drive emulator's plant (powerOnArgs())
// and the sessions' model of it (their hold and approach), so that the hold holds the arm that
// is there (with the emulator's default subject and the sessions' own, the approach found the
// arm moved 0.1-0.18 rad by the enable window's hold).
inline constexpr const char* kBenchSubject = "exo";
inline constexpr double kPowerOnShoulder = 0.0;
inline constexpr double kPowerOnElbow = 0.0;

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
    // Homed in place; the master waits for the brakes well beyond their own delays (25 / 12 ms):
    // on the one emulated CPU the drive emulator may take the brake's RPDO2 late, and a probe or
    // a torque begun on a brake still holding says nothing.
    auto joint = [](double home_angle) {
        return "    homing_method: current-position\n    home_angle: " +
               std::to_string(home_angle) +
               "\n    brake_release_delay_s: 0.15\n    brake_engage_delay_s: 0.1\n";
    };
    // The classic mapping: the velocity the drives measure. The loop's SYNCs are not a period
    // apart under software emulation, while the emulated plant steps a period per SYNC: the
    // compact mapping's velocity, from the positions over the bus clock, would not be the
    // plant's. (vcan has no wire: the load's figure, 61 % at 1 Mbit/s, is nominal.)
    writeFile(
        f.drives,
        "drives:\n  pdo_mapping: classic\n  bus_load_limit: 0.7\n"
        "  tpdo_wait_s: 0.02\n  missing_tpdo_cycles: " +
            std::to_string(t.missing_tpdo_cycles) +
            "\n  sdo_timeout_s: 0.5\n  heartbeat_consumer_timeout_ms: " +
            std::to_string(t.heartbeat_consumer_timeout_ms) +
            "\n  master_heartbeat_ms: " + std::to_string(t.master_heartbeat_ms) +
            "\n  master_heartbeat_timeout_ms: " + std::to_string(t.master_heartbeat_timeout_ms) +
            "\n  shoulder:\n" + joint(kPowerOnShoulder) + "  elbow:\n" + joint(kPowerOnElbow));
    writeFile(f.config, "session:\n  period: 0.004\nsafety:\n  max_control_gap: " +
                            std::to_string(t.max_control_gap_s) + "\n  max_missed_share: " +
                            std::to_string(t.max_missed_share) + "\n  watchdog_timeout: 3.0\n");
    return f;
}

// The drive emulator's arguments for the bench's power-on: the posture, and nobody in the
// device (commissioning's condition: with the default subject strapped in, the shoulder's
// direction check at this posture saw a third of the bare arm's response, under its threshold).
inline std::vector<std::string> powerOnArgs() {
    return {"--power-on-posture", std::to_string(kPowerOnShoulder), std::to_string(kPowerOnElbow),
            "--subject", kBenchSubject};
}

// Commissions the bench's drives once after the emulator's power-on, as `device home` would:
// a short `run --home` (the direction check, the homing, the move to rest, then half a second
// of session from there), with files of its own in `dir` that give the drives and the master
// two seconds of silence before they call it a fault (the emulated CPU stalls now and then;
// the session's own set-up writes its drives' watch of the master again). True when it
// completed; `output` is what it said. A failed one leaves the arm where it stopped: power the
// emulator up again before trying again.
inline bool homeBench(const std::string& dir, const std::string& name, std::string& output) {
    BenchTimeouts tolerant;
    tolerant.master_heartbeat_timeout_ms = 2000;
    tolerant.heartbeat_consumer_timeout_ms = 2000;
    tolerant.missing_tpdo_cycles = 250;
    tolerant.max_control_gap_s = 1.5;
    tolerant.max_missed_share = 0.99;
    const BenchFiles f = writeBenchFiles(dir, name + "-homing", tolerant);
    const std::string out_path = dir + "/" + name + "-homing.out";
    const pid_t pid = spawn({cliPath(), "run", "--backend", "can:vcan0", "--realtime", "--home",
                             "--approach", "off", "--drives", f.drives, "--config", f.config,
                             "--controller", "pd", "--duration", "0.5", "--subject", kBenchSubject},
                            out_path);
    const int status = waitExit(pid, 120.0);
    if (status < 0) {
        kill(pid, SIGKILL);
        waitExit(pid, 10.0);
    }
    output = readFile(out_path);
    return status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace exo::hal::test
