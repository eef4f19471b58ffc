#include "services/session/session_backend.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "core/exercise/line_trajectory.h"

namespace exo::services {

hal::DriveConfig sessionDriveConfig(const ResolvedRun& run, const std::string& drives_path) {
    hal::DriveConfig drives = hal::driveConfigFor(run.config.plant);
    if (!drives_path.empty()) drives = hal::loadDriveConfig(drives_path, drives);
    return drives;
}

void requireGapBelowDriveTimeout(const SafetyLimits& safety, const std::string& backend,
                                 const hal::DriveConfig& drives) {
    if (backend == "sim") return;
    const double limit_s = (drives.master_heartbeat_timeout_ms - drives.master_heartbeat_ms) * 1e-3;
    if (safety.max_control_gap < limit_s) return;
    throw std::invalid_argument(fmt::format(
        "safety.max_control_gap ({:.0f} ms) must be below the drives' "
        "master_heartbeat_timeout_ms ({} ms) minus one master_heartbeat_ms ({} ms), that is "
        "below {:.0f} ms: the application must stop the exercise before the drives stop by "
        "themselves. Lower safety.max_control_gap or raise master_heartbeat_timeout_ms in the "
        "drives file",
        safety.max_control_gap * 1e3, drives.master_heartbeat_timeout_ms,
        drives.master_heartbeat_ms, limit_s * 1e3));
}

SessionBackend makeSessionBackend(const std::string& name, const ResolvedRun& run,
                                  std::uint64_t seed, const std::string& drives_path,
                                  bool record_frames, const std::optional<Vec2>& power_on_posture,
                                  bool without_subject) {
    hal::HardwareBackendOptions b;
    b.name = name;
    b.drives = sessionDriveConfig(run, drives_path);
    b.record_frames = record_frames;
    b.without_subject = without_subject;
    // The commissioning's tens of thousands of frames come before the session drains any.
    if (record_frames && without_subject) b.ring_capacity = std::size_t{1} << 20;
    if (record_frames && name == "sim") {
        throw std::invalid_argument(
            "--can-log needs a CAN backend: --backend can-emulated or can:IFACE");
    }
    const Vec2 start = run.line_trajectory ? LineTrajectory().start() : startPosition(run.exercise);
    if (power_on_posture) b.device.power_on_posture = *power_on_posture;
    b.device.bitrate = b.drives.bitrate;  // one bus: the emulated wire runs at drives.yaml's
    return hal::makeHardwareBackend(b, run.plant, run.config.period, seed, start);
}

void requirePacedForRealHardware(const std::string& backend, bool realtime,
                                 const std::string& command) {
    if (realtime || backend.rfind("can:", 0) != 0) return;
    throw std::invalid_argument(fmt::format(
        "--backend {}: `{}` would drive the real drives on {} free-running, faster than real "
        "time; a real CAN interface is only ever driven paced and supervised. Use: "
        "exorehab-cli run --backend {} --realtime (or exorehab-cli session run ... --realtime)",
        backend, command, backend.substr(4), backend));
}

namespace {

// "stall:MS": the hold in s, or nothing when `name` is not a stall.
std::optional<double> stallHold(const std::string& text, const std::string& name, bool realtime) {
    if (name.rfind("stall:", 0) != 0) return std::nullopt;
    const auto ms = parseNumberText(name.substr(6));
    if (!ms || *ms <= 0.0 || *ms > 10000.0) {
        throw std::invalid_argument(fmt::format(
            "--inject '{}': expected stall:MS@SECONDS with MS a hold of 0 to 10000 ms, e.g. "
            "stall:30@5",
            text));
    }
    if (!realtime) {
        throw std::invalid_argument(
            fmt::format("--inject '{}': a stall needs a paced session (--realtime, or the GUI): a "
                        "free-running run has no wall clock to miss",
                        text));
    }
    return *ms * 1e-3;
}

}  // namespace

InjectionPlan parseInjections(const std::vector<std::string>& texts, FaultInjector* injector,
                              bool realtime) {
    InjectionPlan plan;
    for (const std::string& text : texts) {
        const auto at = text.find('@');
        const auto seconds =
            at == std::string::npos ? std::nullopt : parseNumberText(text.substr(at + 1));
        if (!seconds || !std::isfinite(*seconds)) {
            throw std::invalid_argument(
                fmt::format("--inject '{}': expected NAME@SECONDS, e.g. stop@20, estop@2.5, nan@3 "
                            "or stall:30@5 "
                            "(seconds of the exercise's clock; negative: on the approach)",
                            text));
        }
        if (plan.count == static_cast<int>(plan.items.size())) {
            throw std::invalid_argument(
                fmt::format("--inject: at most {} injections per session", plan.items.size()));
        }
        const std::string name = text.substr(0, at);
        Injection inj;
        inj.time = *seconds;
        if (const auto hold = stallHold(text, name, realtime)) {
            inj.kind = Injection::Kind::Stall;
            inj.hold_s = *hold;
        } else if (name == "estop") {
            inj.kind = Injection::Kind::EmergencyStop;
        } else if (name == "stop") {
            inj.kind = Injection::Kind::Stop;  // the therapist's Stop, at S of tau
        } else if (name == "nan") {
            inj.kind = Injection::Kind::NonFiniteTorque;
        } else {
            const int id = injector != nullptr ? injector->faultId(name) : -1;
            if (id < 0) {
                throw std::invalid_argument(fmt::format(
                    "--inject '{}': '{}' is not a fault this backend can inject (any backend: "
                    "stop, estop, nan, stall:MS; with --backend can-emulated: heartbeat-loss, "
                    "emcy-overcurrent, "
                    "emcy-following-error, drive-fault, sync-silence, corrupt-frame, "
                    "encoder-jump, bus-off)",
                    text, name));
            }
            inj.kind = Injection::Kind::Hardware;
            inj.fault_id = id;
        }
        plan.items[plan.count++] = inj;
    }
    return plan;
}

}  // namespace exo::services
