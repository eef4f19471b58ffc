#pragma once
// A session's telemetry shaped like the paper's protocol (angles in rad, torques in N m),
// without running the controller: what the plot benchmarks feed the Session page's plots.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/runtime/session_types.h"

namespace exo::bench {

inline TelemetrySample syntheticTelemetry(long cycle, double dt = 0.001) {
    const double t = static_cast<double>(cycle) * dt;
    const double w = 2 * std::numbers::pi / 8.0;
    TelemetrySample x;
    x.cycle = static_cast<std::uint64_t>(cycle);
    x.t = t;
    x.state = SessionState::Running;
    for (int j = 0; j < kJoints; ++j) {
        const double a = j == 0 ? 0.7 : 0.5;
        x.q_des[j] = a * std::sin(w * t + j);
        x.q[j] = a * std::sin(w * (t - 0.08) + j) + 0.003 * std::sin(45 * t);
        x.u_model[j] = (6.0 - 3 * j) * std::sin(1.2 * t + j);
        x.u_robust[j] = 0.3 * std::sin(70 * t + j);
        x.u[j] = x.u_model[j] + x.u_robust[j];
    }
    x.s_norm = 0.8 * std::exp(-t / 3) + 0.02 * (1 + std::sin(30 * t));
    x.w_norm = 1.5 * (1 - std::exp(-t / 6));
    return x;
}

}  // namespace exo::bench
