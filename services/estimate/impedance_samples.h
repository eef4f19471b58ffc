#pragma once
// The recorded log made ready for the impedance fit: the samples of the session running, cut
// where the log is not contiguous, q differentiated and the torque smoothed by one
// Savitzky-Golay filter, decimated, and the exoskeleton's own model torque taken off.
#include <vector>

#include "core/math/types.h"
#include "core/model/arm_dynamics.h"
#include "core/runtime/session_types.h"

namespace exo::services {

struct ArmSample {
    double t = 0.0;  // s, the session's exercise time
    Vec2 q = Vec2::Zero();
    Vec2 dq = Vec2::Zero();
    Vec2 ddq = Vec2::Zero();
    Vec2 tau = Vec2::Zero();  // the arm's torque: measured less the exoskeleton's model
};

struct ArmSamples {
    std::vector<ArmSample> samples;
    double period = 0.0;  // s between two of them (the log's period times the decimation)
};

// The log's period is taken from its time stamps (0.001 s when it has fewer than two).
ArmSamples armSamples(const std::vector<TelemetrySample>& log, const ArmDynamics& exo,
                      int half_window, int decimation);

}  // namespace exo::services
