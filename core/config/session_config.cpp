#include "core/config/session_config.h"

#include <fmt/format.h>

#include "core/config/yaml_fields.h"

namespace exo {

void applySessionConfig(const YAML::Node& root, const std::string& source, SessionParams& params) {
    const YamlFields f(source);
    if (!root || !root.IsMap()) return;
    if (const auto n = root["session"]) {
        const std::string k = "session";
        f.allowOnly(n, k,
                    {"period", "wake_spin_us", "pause_ramp_time", "return_speed", "rest_hold_time",
                     "approach", "approach_speed", "approach_min_time", "hold", "hold_kp",
                     "hold_kd", "hold_ki", "hold_integral_limit", "hold_release_time",
                     "hold_error_ok", "realtime_priority", "telemetry_capacity", "event_capacity"});
        f.read(n, k, "hold", params.hold.enabled);
        f.read(n, k, "hold_kp", params.hold.kp);
        f.read(n, k, "hold_kd", params.hold.kd);
        f.read(n, k, "hold_ki", params.hold.ki);
        f.read(n, k, "hold_integral_limit", params.hold.integral_limit);
        f.read(n, k, "hold_release_time", params.hold.release_time);
        f.read(n, k, "hold_error_ok", params.hold.error_ok);
        f.read(n, k, "approach", params.approach.enabled);
        f.read(n, k, "approach_speed", params.approach.speed);
        f.read(n, k, "approach_min_time", params.approach.min_time);
        f.read(n, k, "wake_spin_us", params.wake_spin_us);
        f.read(n, k, "pause_ramp_time", params.pause_ramp_time);
        f.read(n, k, "return_speed", params.return_speed);
        f.read(n, k, "rest_hold_time", params.rest_hold_time);
        f.read(n, k, "realtime_priority", params.realtime_priority);
        int telemetry = static_cast<int>(params.telemetry_capacity);
        int events = static_cast<int>(params.event_capacity);
        f.read(n, k, "telemetry_capacity", telemetry);
        f.read(n, k, "event_capacity", events);
        if (telemetry < 16 || events < 16) {
            f.fail(n, "session.telemetry_capacity and session.event_capacity must be at least 16");
        }
        params.telemetry_capacity = static_cast<std::size_t>(telemetry);
        params.event_capacity = static_cast<std::size_t>(events);
    }
    if (const auto n = root["safety"]) {
        const std::string k = "safety";
        auto& s = params.safety;
        if (const auto old = n["max_consecutive_overruns"]) {
            f.fail(old,
                   "'safety.max_consecutive_overruns' is gone: timing is judged in time now. Use "
                   "'safety.max_control_gap' (s, default 0.025: a longer gap ends the exercise "
                   "with the smooth stop), 'safety.stall_warning' (s, default 0.005) and "
                   "'safety.max_missed_share' (default 0.2 of the deadlines in any 1 s)");
        }
        f.allowOnly(
            n, k,
            {"position_margin", "velocity_limit", "tracking_error_limit", "saturation_cycles_limit",
             "stall_warning", "max_control_gap", "max_missed_share", "watchdog_timeout"});
        f.read(n, k, "position_margin", s.position_margin);
        f.read(n, k, "velocity_limit", s.velocity_limit);
        f.read(n, k, "tracking_error_limit", s.tracking_error_limit);
        int saturation = static_cast<int>(s.saturation_cycles_limit);
        f.read(n, k, "saturation_cycles_limit", saturation);
        s.saturation_cycles_limit = saturation;
        f.read(n, k, "stall_warning", s.stall_warning);
        f.read(n, k, "max_control_gap", s.max_control_gap);
        f.read(n, k, "max_missed_share", s.max_missed_share);
        f.read(n, k, "watchdog_timeout", s.watchdog_timeout);
    }
    try {
        params.validate();
    } catch (const std::invalid_argument& e) {
        throw ConfigError(fmt::format("{}: {}", source, e.what()));
    }
}

SessionParams loadSessionParams(const std::string& path, double period,
                                const std::array<JointLimits, kJoints>& range_of_motion) {
    SessionParams params;
    params.period = period;
    params.safety.range_of_motion = range_of_motion;
    if (!path.empty()) applySessionConfig(loadYamlFile(path), path, params);
    params.validate();
    return params;
}

}  // namespace exo
