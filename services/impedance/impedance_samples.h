#pragma once
// The recorded log made ready for the impedance fit: the samples of the session running, cut
// where the log is not contiguous, q differentiated and the torque smoothed by one
// kernel (core/estimate/smooth_derivative.h), decimated, and the exoskeleton's own model torque
// taken off.
#include <array>
#include <vector>

#include "core/math/types.h"
#include "core/model/arm_dynamics.h"
#include "core/runtime/session_types.h"
#include "services/impedance/motion_log.h"

namespace exo::services {

struct ArmSample {
    double t = 0.0;  // s, the exercise's clock tau (the session time t in older logs)
    Vec2 q = Vec2::Zero();
    Vec2 dq = Vec2::Zero();
    Vec2 ddq = Vec2::Zero();
    Vec2 tau = Vec2::Zero();  // the arm's torque: measured less the exoskeleton's model
    // The smoothed sin q1 and sin(q1 + q2): the arm's gravity columns.
    double sin1 = 0.0, sin12 = 0.0;
    std::size_t centre = 0;  // its index in ArmSamples::velocity
};

// What is not linear in the signals (friction, gravity, the reflex) is evaluated at the full
// rate and then smoothed by the kernel, as the torque is: the smoothed terms then match the
// smoothed torque, where the term of the smoothed signal would not (on the velocity ramps the
// reflex's kink and the friction's turn are smeared over the kernel's width).
struct ArmSamples {
    std::vector<ArmSample> samples;
    double period = 0.0;  // s between two of them (the log's period times the decimation)
    // The full-rate velocity (central differences of q) of every sample, and the kernel's
    // 2m + 1 smoothing weights: column(f)[row] = sum_k weights[k] f(velocity[centre - m + k]).
    std::array<std::vector<double>, kJoints> velocity;
    std::vector<double> weights;

    template <typename F>
    double smoothed(int joint, const ArmSample& row, F f) const {
        const std::size_t first = row.centre - (weights.size() - 1) / 2;
        double sum = 0.0;
        for (std::size_t k = 0; k < weights.size(); ++k) {
            sum += weights[k] * f(velocity[joint][first + k]);
        }
        return sum;
    }
};

// The log's period is taken from its time stamps (0.001 s when it has fewer than two).
ArmSamples armSamples(const MotionLog& log, const ArmDynamics& exo, int half_window,
                      int decimation);

}  // namespace exo::services
