// Inside the VM on vcan0: one master per bus (issue 17). The drive emulator and a
// `run --backend can:vcan0 --realtime` session run as processes; next to the running
// session a second one is started:
//   - on this machine: refused by the interface lock, naming the first's pid;
//   - as if from another PC (its own $XDG_RUNTIME_DIR, so another lock file): refused by
//     what it hears on the wire, the first session's SYNC.
// Each is refused within 200 ms of its start, sending nothing; the first session completes
// without a fault. Then a session is killed (SIGKILL) while driving, and the next one
// starts normally: the kernel released the dead holder's lock. One line per refusal:
//   one-master case=local|wire refused_ms=X baseline_ms=Y added_ms=X-Y
// Starting the program under software emulation takes about half a second even at the
// top priority, so the limit is on what the refusal adds: each refused session is timed
// from fork to exit next to the same command on an interface of its own (can:nosuch0:
// it gets its lock and fails at once opening the bus), and the difference is checked.
// Both run at SCHED_FIFO 90, above the session's 80: on the one emulated CPU the running
// session's SCHED_FIFO threads leave a normal process a few per cent of it. The drives
// and the master get two seconds of silence before they call it a fault: the emulated CPU
// stalls the session now and then, and the watch is not what this tests. The refused
// sessions listen for up to 2 x 100 ms (their own drives file) so that such a stall of
// the first session cannot hide it; they are refused at its first SYNC.
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "emulator_log_lines.h"
#include "guest_bench_files.h"
#include "guest_processes.h"

namespace exo::hal {
namespace {

using namespace exo::hal::test;

constexpr double kRefusalLimitMs = 200.0;
constexpr int kRefusedPriority = 90;
constexpr int kTries = 2;

// spawn(), the child at SCHED_FIFO `priority` (0: as this process).
pid_t spawnAt(int priority, const std::vector<std::string>& args, const std::string& out) {
    const pid_t pid = fork();
    if (pid == 0) {
        sched_param p{};
        p.sched_priority = priority;
        if (priority > 0 && sched_setscheduler(0, SCHED_FIFO, &p) != 0) _exit(126);
        std::freopen(out.c_str(), "w", stdout);
        dup2(fileno(stdout), STDERR_FILENO);
        std::vector<char*> argv;
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        std::perror("execv");
        _exit(127);
    }
    return pid;
}

bool exitedWithError(int status) {
    return status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) != 0;
}

class GuestOneMaster : public ::testing::Test {
  protected:
    void SetUp() override {
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        emulator_log = dir + "/one-master-" + test + ".log";
        unlink(emulator_log.c_str());  // waited for below: not an earlier test's
        BenchTimeouts tolerant;
        tolerant.master_heartbeat_timeout_ms = 2000;
        tolerant.heartbeat_consumer_timeout_ms = 2000;
        tolerant.missing_tpdo_cycles = 250;
        // Each timed start below freezes the session for 0.3 s, and up to 0.5 s when the host
        // is busy (505 ms seen with ctest -j2): the limit leaves room for that.
        tolerant.max_control_gap_s = 1.5;
        tolerant.max_missed_share = 0.99;  // the timed runs below freeze it for ~0.3 s each
        bench = writeBenchFiles(dir, "one-master", tolerant);
        tolerant.master_heartbeat_ms = 100;
        second_bench = writeBenchFiles(dir, "one-master-second", tolerant);
        emulator =
            spawn({cliPath(), "drive-emulator", "--bus", "can:vcan0", "--drives", bench.drives,
                   "--log", emulator_log, "--config", bench.config, "--realtime"},
                  dir + "/one-master-emulator.out");
        ASSERT_TRUE(waitForLog(
            emulator_log, 30.0,
            [](const std::string& log) { return log.find("# times:") != std::string::npos; }))
            << "the drive emulator did not start: " << readFile(dir + "/one-master-emulator.out");
    }
    void TearDown() override {
        kill(emulator, SIGTERM);
        if (waitExit(emulator, 10.0) < 0) kill(emulator, SIGKILL);
    }

    // The refused sessions (priority > 0) take their own drives file.
    pid_t startSession(const std::string& name, double duration, int priority = 0,
                       const std::string& backend = "can:vcan0") {
        const BenchFiles& files = priority > 0 ? second_bench : bench;
        return spawnAt(priority,
                       {cliPath(), "run", "--backend", backend, "--realtime", "--drives",
                        files.drives, "--config", files.config, "--controller", "pd", "--duration",
                        std::to_string(duration)},
                       out(name));
    }
    std::string out(const std::string& name) const { return dir + "/one-master-" + name + ".out"; }

    // Waits until both drives reach "Operation enabled" after the log's first `from`
    // characters and then receive the session's heartbeat (its loop cycles), or
    // `session` has exited.
    bool waitDriving(pid_t session, std::size_t from) {
        auto driving = [from](const std::string& log) {
            if (log.size() <= from) return false;
            int enabled = 0;
            for (const LogLine& l : parseLog(log.substr(from))) {
                if (l.node != 0 && l.state == "Operation enabled") ++enabled;
                if (enabled >= 2 && l.heartbeat) return true;
            }
            return false;
        };
        waitForLog(emulator_log, 60.0,
                   [&](const std::string& log) { return driving(log) || hasExited(session); });
        return driving(readFile(emulator_log));
    }

    // Runs a command to its end at SCHED_FIFO 90; its exit status and fork-to-exit time.
    struct Timed {
        int status = -1;
        double ms = 0.0;
        std::string output;
    };
    Timed timedRun(const std::string& name, const std::string& backend) {
        Timed r;
        sleepFor(1.0);  // at most one such freeze of the first session in any second
        const double start = monotonicNow();
        const pid_t pid = startSession(name, 2.0, kRefusedPriority, backend);
        r.status = waitExit(pid, 10.0);
        r.ms = (monotonicNow() - start) * 1e3;
        if (r.status < 0) {
            kill(pid, SIGKILL);
            waitExit(pid, 5.0);
        }
        r.output = readFile(out(name));
        return r;
    }
    // A second session next to the running one, and the same command failing at once on
    // an interface of its own: what the refusal adds to starting the program. Each is
    // run kTries times, interleaved, and the fastest of each counts: the emulated CPU's
    // host is shared, and a slow start says nothing about the refusal.
    Timed startRefused(const std::string& name) {
        double baseline_ms = 1e9;
        double refused_ms = 1e9;
        Timed r;
        for (int k = 0; k < kTries; ++k) {
            const Timed baseline = timedRun(name + "-baseline", "can:nosuch0");
            EXPECT_NE(baseline.output.find("no CAN interface 'nosuch0'"), std::string::npos)
                << baseline.output;
            baseline_ms = std::min(baseline_ms, baseline.ms);
            const Timed refused = timedRun(name, "can:vcan0");
            EXPECT_TRUE(exitedWithError(refused.status)) << "try " << k << ": " << refused.output;
            r = refused;  // the checks below read the last one
            refused_ms = std::min(refused_ms, refused.ms);
        }
        std::printf("one-master case=%s refused_ms=%.1f baseline_ms=%.1f added_ms=%.1f\n",
                    name.c_str(), refused_ms, baseline_ms, refused_ms - baseline_ms);
        std::fflush(stdout);
        r.ms = refused_ms - baseline_ms;
        return r;
    }

    const std::string dir = "/tmp";
    std::string emulator_log;
    BenchFiles bench;
    BenchFiles second_bench;
    pid_t emulator = -1;
};

// verifies: RC-22 RC-23
TEST_F(GuestOneMaster, ASecondMasterIsRefusedAndTheFirstCompletesUndisturbed) {
    const pid_t first = startSession("first", 20.0);
    ASSERT_TRUE(waitDriving(first, 0))
        << "the first session never drove: " << readFile(out("first"));
    const std::size_t log_at_second = readFile(emulator_log).size();

    const Timed local = startRefused("local");
    EXPECT_TRUE(exitedWithError(local.status)) << local.output;
    EXPECT_NE(local.output.find("vcan0 is driven by another ExoRehab process (pid " +
                                std::to_string(first) + ", since "),
              std::string::npos)
        << local.output;
    EXPECT_LE(local.ms, kRefusalLimitMs);

    // Another PC: its own runtime folder, so its own lock; the wire tells.
    const std::string other_pc = dir + "/other-pc";
    mkdir(other_pc.c_str(), 0700);
    setenv("XDG_RUNTIME_DIR", other_pc.c_str(), 1);
    const Timed wire = startRefused("wire");
    unsetenv("XDG_RUNTIME_DIR");
    EXPECT_TRUE(exitedWithError(wire.status)) << wire.output;
    // The first session's heartbeat or SYNC, whichever came first.
    EXPECT_NE(wire.output.find("another CANopen master is active: "), std::string::npos)
        << wire.output;
    EXPECT_NE(wire.output.find(" from another master on vcan0 (heard "), std::string::npos)
        << wire.output;
    EXPECT_EQ(wire.output.find("driven by another ExoRehab process"), std::string::npos)
        << "the other PC's own lock refused it: " << wire.output;
    EXPECT_LE(wire.ms, kRefusalLimitMs);
    const double refused_by = monotonicNow();
    EXPECT_FALSE(hasExited(first)) << "the first session ended before the refusals did";

    // The first session: completed, no fault, and its drives never left "Operation
    // enabled" while the others were refused (nothing reached them).
    const int status = waitExit(first, 90.0);
    const std::string first_out = readFile(out("first"));
    if (status < 0) kill(first, SIGKILL);
    EXPECT_TRUE(status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0) << first_out;
    EXPECT_NE(first_out.find("session completed"), std::string::npos) << first_out;
    EXPECT_EQ(first_out.find("aborted"), std::string::npos) << first_out;
    const std::string during = readFile(emulator_log).substr(log_at_second);
    for (const int node : {1, 2}) {
        std::string first_change;  // after the second sessions began
        double at = 0.0;
        for (const LogLine& l : parseLog(during)) {
            if (l.node != node || l.state.empty() || !first_change.empty()) continue;
            first_change = l.state;
            at = l.t;
        }
        EXPECT_EQ(first_change, "Ready to switch on")
            << "node " << node << ": not the first session's orderly stop\n"
            << stateLines(during);
        EXPECT_GT(at, refused_by) << "node " << node << " changed state during the refusals";
    }
}

// verifies: RC-22
TEST_F(GuestOneMaster, AfterTheHolderIsKilledTheNextSessionStartsNormally) {
    const pid_t killed = startSession("killed", 20.0);
    ASSERT_TRUE(waitDriving(killed, 0)) << readFile(out("killed"));
    kill(killed, SIGKILL);
    waitExit(killed, 10.0);
    const std::size_t log_at_next = readFile(emulator_log).size();

    const pid_t next = startSession("next", 2.0);
    EXPECT_TRUE(waitDriving(next, log_at_next)) << readFile(out("next"));
    const int status = waitExit(next, 90.0);
    const std::string next_out = readFile(out("next"));
    if (status < 0) kill(next, SIGKILL);
    EXPECT_TRUE(status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0) << next_out;
    EXPECT_NE(next_out.find("session completed"), std::string::npos) << next_out;
    EXPECT_EQ(next_out.find("driven by another"), std::string::npos) << next_out;
}

}  // namespace
}  // namespace exo::hal
