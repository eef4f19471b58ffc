#include "core/runtime/safety_supervisor.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace exo {

SessionEvent makeEvent(double t, EventCode code, int joint, double value, double limit,
                       const char* format, ...) noexcept {
    SessionEvent e;
    e.t = t;
    e.code = code;
    e.joint = joint;
    e.values = {value, limit};
    va_list args;
    va_start(args, format);
    std::vsnprintf(e.message.data(), e.message.size(), format, args);
    va_end(args);
    return e;
}

SafetySupervisor::SafetySupervisor(const SafetyLimits& limits, const Vec2& torque_limits) noexcept
    : limits_(limits), torque_limits_(torque_limits) {}

std::optional<SessionEvent> SafetySupervisor::check(const CycleSignals& s) noexcept {
    if (!s.q.allFinite() || !s.dq.allFinite() || !s.q_des.allFinite() || !s.u_cmd.allFinite()) {
        const NonFiniteSignal which = !s.q.allFinite()       ? NonFiniteSignal::Position
                                      : !s.dq.allFinite()    ? NonFiniteSignal::Velocity
                                      : !s.q_des.allFinite() ? NonFiniteSignal::Desired
                                                             : NonFiniteSignal::Torque;
        static constexpr const char* kWhat[] = {"joint position", "joint velocity",
                                                "desired position", "controller torque"};
        return makeEvent(s.t, EventCode::NonFinite, -1, static_cast<double>(which), 0.0,
                         "non-finite %s", kWhat[static_cast<int>(which)]);
    }
    if (s.hardware_fault) {
        const char* reason = s.fault != nullptr ? s.fault->message.data() : "hardware fault";
        return makeEvent(s.t, EventCode::HardwareFault, s.fault ? s.fault->joint : -1,
                         s.fault ? static_cast<double>(s.fault->detail) : 0.0, 0.0, "hardware: %s",
                         reason);
    }
    for (int j = 0; j < kJoints; ++j) {
        const auto& rom = limits_.range_of_motion[j];
        const double low = rom.position_min - limits_.position_margin;
        const double high = rom.position_max + limits_.position_margin;
        if (s.q[j] < low || s.q[j] > high) {
            const double limit = s.q[j] < low ? low : high;
            return makeEvent(s.t, EventCode::PositionLimit, j, s.q[j], limit,
                             "joint %d (%s) at %.4f rad, beyond the range of motion limit %.4f rad",
                             j + 1, kJointNames[j], s.q[j], limit);
        }
        if (std::fabs(s.dq[j]) > limits_.velocity_limit[j]) {
            return makeEvent(s.t, EventCode::VelocityLimit, j, s.dq[j], limits_.velocity_limit[j],
                             "joint %d (%s) at %.3f rad/s, above the velocity limit %.3f rad/s",
                             j + 1, kJointNames[j], s.dq[j], limits_.velocity_limit[j]);
        }
        const double error = s.q_des[j] - s.q[j];
        if (std::fabs(error) > limits_.tracking_error_limit) {
            return makeEvent(s.t, EventCode::TrackingError, j, error, limits_.tracking_error_limit,
                             "joint %d (%s) tracking error %.4f rad exceeds %.4f rad", j + 1,
                             kJointNames[j], error, limits_.tracking_error_limit);
        }
    }
    const bool saturated = (s.u_cmd.cwiseAbs() - torque_limits_).maxCoeff() > 0.0;
    saturated_run_ = saturated ? saturated_run_ + 1 : 0;
    if (saturated) ++saturated_total_;
    if (saturated_run_ > limits_.saturation_cycles_limit) {
        return makeEvent(s.t, EventCode::TorqueSaturation, -1, static_cast<double>(saturated_run_),
                         static_cast<double>(limits_.saturation_cycles_limit),
                         "torque at the actuator limit for %ld consecutive cycles", saturated_run_);
    }
    if (limits_.watchdog_enabled && s.heartbeat_age > limits_.watchdog_timeout) {
        return makeEvent(s.t, EventCode::CommandWatchdog, -1, s.heartbeat_age,
                         limits_.watchdog_timeout,
                         "no heartbeat from the application for %.3f s (limit %.3f s)",
                         s.heartbeat_age, limits_.watchdog_timeout);
    }
    return std::nullopt;
}

}  // namespace exo
