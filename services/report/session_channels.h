#pragma once
// The channels the session plots draw, and how each is read from a telemetry sample: one
// mapping for the live plots (fed at 1 kHz), the stored session's series (History, PDF) and
// anything else that plots a session. Angles in degrees, torques in N m.
#include <array>
#include <cstddef>

#include "core/math/degrees.h"
#include "core/runtime/session_types.h"

namespace exo::report {

enum class SessionChannel {
    DesiredShoulder,  // degrees
    MeasuredShoulder,
    DesiredElbow,
    MeasuredElbow,
    ErrorShoulder,  // q_des - q, degrees
    ErrorElbow,
    TorqueShoulder,  // applied u, N m
    ModelShoulder,   // u_NN
    RobustShoulder,  // u_SM
    TorqueElbow,
    ModelElbow,
    RobustElbow,
    SNorm,  // ||s||, rad/s
    WNorm,  // ||W_hat||
    Count
};
inline constexpr int kSessionChannels = static_cast<int>(SessionChannel::Count);

using ChannelValues = std::array<double, kSessionChannels>;

// The controller's own state, unknown (not zero) once it stopped running: ||s||, ||W_hat||.
inline constexpr bool controllerState(SessionChannel c) noexcept {
    return c == SessionChannel::SNorm || c == SessionChannel::WNorm;
}

// Every channel's value in `s`, indexed by SessionChannel.
inline ChannelValues channelValues(const TelemetrySample& s) noexcept {
    const Vec2 e = s.q_des - s.q;
    return {toDegrees(s.q_des[0]),
            toDegrees(s.q[0]),
            toDegrees(s.q_des[1]),
            toDegrees(s.q[1]),
            toDegrees(e[0]),
            toDegrees(e[1]),
            s.u[0],
            s.u_model[0],
            s.u_robust[0],
            s.u[1],
            s.u_model[1],
            s.u_robust[1],
            s.s_norm,
            s.w_norm};
}

}  // namespace exo::report
