// Inside the VM on vcan0: the faults only a separate process shows (issue 13). The drive
// emulator (`exorehab-cli drive-emulator`) and a `run --backend can:vcan0 --realtime`
// session run as two processes; at 2 s of the session the session process is (a) killed
// (SIGKILL) or (b) stopped (SIGSTOP, a hung process). Both drives must leave "Operation
// enabled" on their own within the consumer timeout plus one heartbeat period of the
// master's last heartbeat, and the plant's torque must be 0 from then on. Times are
// CLOCK_MONOTONIC: the master's heartbeat frames as a capture socket of this test saw
// them on the wire (candump-style; the emulator's log of the heartbeats each drive
// received must agree), the drives' state changes from the emulator's log. One line per
// drive and case:
//   master-loss case=kill|stop node=N stop_ms=X
// The stopped master, continued afterwards, must find the drives faulted and end its
// session aborted with the reason.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "emulator_log_lines.h"
#include "guest_bench_files.h"
#include "guest_processes.h"
#include "hal/can/socket_can_bus.h"

namespace exo::hal {
namespace {

using namespace exo::hal::test;

constexpr int kNodes[] = {1, 2};

// The master's heartbeat frames on vcan0 with their kernel receive times, like
// `candump -t` on 0x77F, from a socket and a thread of this test.
class HeartbeatCapture {
  public:
    HeartbeatCapture() : bus_("vcan0") {
        const CanFilter master{0x77F, 0x7FF};
        bus_.setFilters(&master, 1);
        times_.reserve(100000);
        thread_ = std::thread([this] {
            while (!stop_) {
                CanFrame f;
                if (bus_.receive(f, monotonicNow() + 0.01) == CanStatus::Ok) {
                    times_.push_back(f.timestamp);
                }
            }
        });
    }
    ~HeartbeatCapture() { stop(); }
    // Ends the capture; the times are readable from then on.
    const std::vector<double>& stop() {
        stop_ = true;
        if (thread_.joinable()) thread_.join();
        return times_;
    }

  private:
    SocketCanBus bus_;
    std::vector<double> times_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

struct Attempt {
    bool enabled = false;  // both drives reached Operation enabled
    double session_start = 0.0;
    double signalled = 0.0;
    std::vector<double> wire;  // the master's heartbeats on the wire
    std::string log;           // the emulator's, up to 1 s after the signal
    std::string run_output;
    std::string master_end;  // the stopped master's output once continued
    int emulator_status = -1;
    std::string emulator_log_at_end;
};

Attempt runAttempt(const char* name, int signal) {
    const std::string dir = "/tmp";
    const BenchFiles bench = writeBenchFiles(dir, "master-loss");
    const std::string& drives = bench.drives;
    const std::string& config = bench.config;
    const std::string emulator_log = dir + "/emulator-" + name + ".log";
    const std::string run_out = dir + "/run-" + name + ".out";
    Attempt a;
    const pid_t emulator = spawn({cliPath(), "drive-emulator", "--bus", "can:vcan0", "--drives",
                                  drives, "--log", emulator_log, "--config", config, "--realtime"},
                                 dir + "/emulator-" + name + ".out");
    if (!waitForLog(emulator_log, 30.0, [](const std::string& log) {
            return log.find("# times:") != std::string::npos;
        })) {
        kill(emulator, SIGKILL);
        waitExit(emulator, 10.0);
        a.run_output =
            "the drive emulator did not start: " + readFile(dir + "/emulator-" + name + ".out");
        return a;
    }
    HeartbeatCapture capture;
    const pid_t master =
        spawn({cliPath(), "run", "--backend", "can:vcan0", "--realtime", "--drives", drives,
               "--config", config, "--controller", "pd", "--duration", "20"},
              run_out);
    a.enabled = waitForLog(emulator_log, 60.0,
                           [master](const std::string& log) {
                               return bothEnabled(log) || hasExited(master);
                           }) &&
                bothEnabled(readFile(emulator_log));
    a.session_start = monotonicNow();
    if (a.enabled) sleepFor(2.0);
    a.signalled = monotonicNow();
    kill(master, signal);
    sleepFor(1.0);  // far longer than the limit
    a.wire = capture.stop();
    a.log = readFile(emulator_log);
    if (signal == SIGSTOP) {
        // Back from the hang: the master must find the drives faulted and say why.
        kill(master, SIGCONT);
        if (waitExit(master, 30.0) < 0) kill(master, SIGKILL);
        a.master_end = readFile(run_out);
    }
    waitExit(master, 10.0);
    a.run_output = readFile(run_out);
    kill(emulator, SIGTERM);
    a.emulator_status = waitExit(emulator, 10.0);
    a.emulator_log_at_end = readFile(emulator_log);
    return a;
}

// Both drives were driving the arm when the master was signalled; else why not.
bool drivingAtTheSignal(const Attempt& a, std::string& why) {
    if (!a.enabled) {
        why = "the session never enabled both drives; run: " + a.run_output;
        return false;
    }
    const std::vector<LogLine> lines = parseLog(a.log);
    for (const int node : kNodes) {
        std::string state_before = "?";
        for (const LogLine& l : lines) {
            if (l.node == node && !l.state.empty() && l.t < a.signalled) state_before = l.state;
        }
        if (state_before != "Operation enabled") {
            why = "node " + std::to_string(node) + " was in '" + state_before +
                  "' when the master was signalled; run: " + a.run_output + "\nstate changes:\n" +
                  stateLines(a.log) + "master heartbeat gaps over 20 ms at node " +
                  std::to_string(node) + ":\n" + heartbeatGaps(lines, node);
            return false;
        }
    }
    return true;
}

void runCase(const char* name, int signal) {
    // The emulated machine stalls now and then (its host is shared): a session it ended
    // before the signal proves nothing either way and is tried again, four tries at most.
    Attempt a;
    std::string why;
    bool ready = false;
    for (int attempt = 1; attempt <= 4 && !ready; ++attempt) {
        a = runAttempt(name, signal);
        ready = drivingAtTheSignal(a, why);
        if (!ready) {
            std::printf("[master-loss] case=%s attempt %d: not driving at the signal, %s\n", name,
                        attempt, why.c_str());
        }
    }
    ASSERT_TRUE(ready) << why;
    const std::string& log = a.log;
    const std::vector<double>& wire = a.wire;
    const double signalled = a.signalled;
    const double session_start = a.session_start;
    EXPECT_TRUE(a.emulator_status >= 0 && WIFEXITED(a.emulator_status) &&
                WEXITSTATUS(a.emulator_status) == 0)
        << "the emulator did not end cleanly on SIGTERM";
    EXPECT_NE(a.emulator_log_at_end.find("# stopped by signal 15"), std::string::npos);

    const std::vector<LogLine> lines = parseLog(log);
    const double limit_ms = kConsumerTimeoutMs + kMasterHeartbeatMs;
    for (int j = 0; j < 2; ++j) {
        const int node = kNodes[j];
        // The drive's current off: the first state after the signal that is not enabled.
        double off = -1.0;
        for (const LogLine& l : lines) {
            if (l.node == node && !l.state.empty() && l.t >= signalled && off < 0.0 &&
                l.state != "Operation enabled") {
                off = l.t;
            }
        }
        ASSERT_GT(off, 0.0) << "node " << node << " never left Operation enabled:\n"
                            << log.substr(log.size() > 3000 ? log.size() - 3000 : 0);
        double last_heartbeat = -1.0;  // on the wire
        for (double t : wire) {
            if (t <= off) last_heartbeat = t;
        }
        double last_received = -1.0;  // by this drive, from the emulator's log
        for (const LogLine& l : lines) {
            if (l.node == node && l.heartbeat && l.t <= off) last_received = l.t;
        }
        ASSERT_GT(last_heartbeat, session_start) << "no master heartbeat on the wire";
        EXPECT_NEAR(last_received, last_heartbeat, 0.005)
            << "node " << node << " did not receive the last heartbeat on the wire";
        const double stop_ms = (off - last_heartbeat) * 1e3;
        std::printf("master-loss case=%s node=%d stop_ms=%.1f\n", name, node, stop_ms);
        std::fflush(stdout);
        EXPECT_LE(stop_ms, limit_ms) << "node " << node;
        EXPECT_GE(stop_ms, kConsumerTimeoutMs - 1.0) << "node " << node << " stopped too early";
        // The plant's torque at this joint is 0 from the current off on.
        int torque_lines = 0;
        for (const LogLine& l : lines) {
            if (l.node != 0 || l.t < off) continue;
            ++torque_lines;
            EXPECT_EQ(l.torque[j], 0.0) << "node " << node << " still drives the arm at t=" << l.t;
        }
        EXPECT_GE(torque_lines, 1) << "the torque's stop was not logged";
    }
    if (signal == SIGSTOP) {
        std::printf("[master-loss] stopped master, continued: %s", a.master_end.c_str());
        EXPECT_NE(a.master_end.find("session aborted"), std::string::npos) << a.master_end;
        EXPECT_NE(a.master_end.find("faulted: heartbeat of the master lost (EMCY 0x8130)"),
                  std::string::npos)
            << a.master_end;
    }
}

// verifies: RC-21
TEST(GuestMasterLoss, AKilledSessionProcessLeavesTheDrivesStoppedByThemselves) {
    runCase("kill", SIGKILL);
}

// verifies: RC-21
TEST(GuestMasterLoss, AStoppedSessionProcessLeavesTheDrivesStoppedByThemselves) {
    runCase("stop", SIGSTOP);
}

}  // namespace
}  // namespace exo::hal
