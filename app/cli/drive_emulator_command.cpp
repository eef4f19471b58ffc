// `drive-emulator`: the two emulated EPOS2 drives and the simulated plant on a SocketCAN
// interface, in real time on their own clock, as a process of their own: a bench
// stand-in that `run --backend can:IFACE --realtime` (or the GUI) drives end to end, on
// vcan as against the real bench. Ends cleanly on SIGINT or SIGTERM.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/run_options.h"
#include "core/runtime/realtime_setup.h"
#include "hal/epos2/socket_can_drives.h"
#include "services/session/run_request.h"

namespace exo::cli {
namespace {

struct DriveEmulatorOptions {
    std::string bus;
    std::string drives_path;
    std::string log_path;
    services::RunRequest request;
    std::vector<double> power_on_posture;  // rad, shoulder and elbow (empty: the default)
    double processing_time_us = -1.0;      // < 0: the device's default
    bool realtime = false;
};

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

extern "C" void onStopSignal(int signal) {
    g_signal.store(signal, std::memory_order_relaxed);
    g_stop.store(true, std::memory_order_relaxed);
}

void installStopHandlers() {
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // no SA_RESTART: the wait ends at once
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

std::string interfaceOf(const std::string& bus) {
    if (bus.rfind("can:", 0) != 0 || bus.size() <= 4) {
        throw std::invalid_argument(fmt::format(
            "--bus {}: expected can:IFACE, a SocketCAN interface (e.g. can:vcan0)", bus));
    }
    return bus.substr(4);
}

// Closes the log file (not stdout) at the end.
struct LogFile {
    explicit LogFile(const std::string& path)
        : file(path.empty() || path == "-" ? stdout : std::fopen(path.c_str(), "w")) {
        if (file == nullptr) throw std::runtime_error(fmt::format("--log {}: cannot write", path));
    }
    ~LogFile() {
        if (file != stdout) std::fclose(file);
    }
    LogFile(const LogFile&) = delete;
    LogFile& operator=(const LogFile&) = delete;
    std::FILE* file;
};

void runDriveEmulator(const DriveEmulatorOptions& o) {
    const std::string iface = interfaceOf(o.bus);
    const services::ResolvedRun run = services::resolveRun(o.request);
    if (run.plant.kind != PlantKind::Exo) {
        throw std::invalid_argument(
            "drive-emulator: the drives move the exoskeleton (--plant exo)");
    }
    hal::DriveConfig drives = hal::driveConfigFor(run.config.plant);
    if (!o.drives_path.empty()) drives = hal::loadDriveConfig(o.drives_path, drives);
    const double dt = run.config.period;
    hal::EmulatedDevice device;
    if (o.power_on_posture.size() == 2) {
        device.power_on_posture = Vec2(o.power_on_posture[0], o.power_on_posture[1]);
    }
    if (o.processing_time_us >= 0.0) device.processing_time_s = o.processing_time_us * 1e-6;
    std::optional<hal::SocketCanDrives> bench_slot;
    try {
        bench_slot.emplace(iface, run.plant.params, run.plant.subject, dt, run.seed, device,
                           drives);
    } catch (const std::runtime_error& e) {
        // The bus's own advice names the session's emulated backend: say how it applies here.
        throw std::runtime_error(fmt::format(
            "drive-emulator --bus {}: {}\n(drive-emulator needs a SocketCAN interface, vcan is "
            "enough; to try the drives without any interface, run the session itself with "
            "--backend can-emulated, no drive-emulator needed)",
            o.bus, e.what()));
    }
    hal::SocketCanDrives& bench = *bench_slot;
    LogFile log_file(o.log_path);
    hal::EmulatorLog log(log_file.file);
    std::string realtime = "normal scheduling";
    if (o.realtime) {
        std::string why_not;
        realtime = lockProcessMemory(why_not) ? "memory locked" : "memory NOT locked: " + why_not;
        realtime += useFifoScheduling(70, why_not) ? "; SCHED_FIFO 70" : "; " + why_not;
    }
    log.comment(
        "exorehab drive-emulator on %s: shoulder node %d, elbow node %d, subject %s, "
        "period %.4f s; the master's heartbeat (node %d) as the drives are told; powered on at "
        "q = (%.3f, %.3f) rad",
        iface.c_str(), drives.joints[0].node_id, drives.joints[1].node_id,
        o.request.subject.c_str(), dt, drives.master_node_id, device.power_on_posture[0],
        device.power_on_posture[1]);
    log.comment("times: CLOCK_MONOTONIC seconds; torque: N m at the joints; %s", realtime.c_str());
    g_stop = false;
    installStopHandlers();
    bench.serve(g_stop, &log);
    log.comment("stopped by signal %d", g_signal.load());
}

}  // namespace

void addDriveEmulatorCommand(CLI::App& app) {
    auto o = std::make_shared<DriveEmulatorOptions>();
    CLI::App* cmd = app.add_subcommand(
        "drive-emulator",
        "two emulated EPOS2 drives and the simulated plant on a SocketCAN interface, as a "
        "bench stand-in for `run --backend can:IFACE` (until SIGINT/SIGTERM)");
    cmd->add_option("--bus", o->bus, "can:IFACE, the SocketCAN interface (e.g. can:vcan0)")
        ->required();
    cmd->add_option("--drives", o->drives_path,
                    "FILE.yaml with node ids, units and heartbeats, as the master's --drives "
                    "(default: those of the plant; see resources/config/drives.yaml)");
    cmd->add_option("--subject", o->request.subject, "exo, s1, s2 or MASS:HEIGHT (kg:m)")
        ->capture_default_str();
    addExerciseOptions(*cmd, o->request);
    cmd->add_option("--seed", o->request.seed, "seed of the measurement noise")
        ->capture_default_str();
    cmd->add_option("--log", o->log_path,
                    "FILE: each drive's state changes, the master's heartbeats and the plant's "
                    "torque, with CLOCK_MONOTONIC times (default: standard output)");
    cmd->add_option("--power-on-posture", o->power_on_posture,
                    "SHOULDER ELBOW: where the arm is when the drives power on (rad; default "
                    "0 0.785, the rest posture): their positions count from there")
        ->expected(2);
    cmd->add_option("--processing-time-us", o->processing_time_us,
                    "the drives' SYNC-to-TPDO processing time (us; default 150)");
    cmd->add_flag("--realtime", o->realtime,
                  "SCHED_FIFO (priority 70, under the master's) and mlockall when permitted");
    cmd->callback([o] { runDriveEmulator(*o); });
}

}  // namespace exo::cli
