#include "app/services/session_backend.h"

#include <stdexcept>

#include <fmt/format.h>

#include "core/exercise/line_trajectory.h"

namespace exo::services {

SessionBackend makeSessionBackend(const std::string& name, const ResolvedRun& run,
                                  std::uint64_t seed, const std::string& drives_path,
                                  bool record_frames) {
    hal::HardwareBackendOptions b;
    b.name = name;
    b.drives = hal::driveConfigFor(run.config.plant);
    if (!drives_path.empty()) b.drives = hal::loadDriveConfig(drives_path, b.drives);
    b.record_frames = record_frames;
    if (record_frames && name == "sim") {
        throw std::invalid_argument(
            "--can-log needs a CAN backend: --backend can-emulated or can:IFACE");
    }
    const Vec2 start = run.line_trajectory ? LineTrajectory().start() : startPosition(run.exercise);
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

InjectionPlan parseInjections(const std::vector<std::string>& texts, FaultInjector* injector) {
    InjectionPlan plan;
    for (const std::string& text : texts) {
        const auto at = text.find('@');
        const auto seconds =
            at == std::string::npos ? std::nullopt : parseNumberText(text.substr(at + 1));
        if (!seconds || *seconds < 0.0) {
            throw std::invalid_argument(
                fmt::format("--inject '{}': expected NAME@SECONDS, e.g. estop@2.5 or nan@3", text));
        }
        if (plan.count == static_cast<int>(plan.items.size())) {
            throw std::invalid_argument(
                fmt::format("--inject: at most {} injections per session", plan.items.size()));
        }
        const std::string name = text.substr(0, at);
        Injection inj;
        inj.time = *seconds;
        if (name == "estop") {
            inj.kind = Injection::Kind::EmergencyStop;
        } else if (name == "nan") {
            inj.kind = Injection::Kind::NonFiniteTorque;
        } else {
            const int id = injector != nullptr ? injector->faultId(name) : -1;
            if (id < 0) {
                throw std::invalid_argument(fmt::format(
                    "--inject '{}': '{}' is not a fault this backend can inject (any backend: "
                    "estop, nan; with --backend can-emulated: heartbeat-loss, emcy-overcurrent, "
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
