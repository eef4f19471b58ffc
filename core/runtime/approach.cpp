#include "core/runtime/approach.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace exo {

QuinticMove planApproach(const Vec2& measured, const DesiredState& target,
                         const ApproachSettings& settings,
                         const std::array<JointLimits, kJoints>& range_of_motion, double period) {
    const QuinticMove move =
        planQuinticMove(measured, target, settings.speed, settings.min_time, period);
    // Every control step of the path, the end included.
    const long steps = std::lround(move.duration() / period);
    for (long i = 0; i <= steps; ++i) {
        const double t = static_cast<double>(i) * period;
        const Vec2 q = move.at(t).q;
        for (int j = 0; j < kJoints; ++j) {
            const JointLimits& rom = range_of_motion[j];
            if (q[j] < rom.position_min - 1e-12 || q[j] > rom.position_max + 1e-12) {
                const bool below = q[j] < rom.position_min;
                throw std::runtime_error(fmt::format(
                    "approach: the path from the arm's posture ({:.3f}, {:.3f}) rad to the "
                    "exercise's start ({:.3f}, {:.3f}) rad would take joint {} ({}) to {:.3f} rad "
                    "at {:.2f} s, {} the subject's range of motion ({} {:.3f} rad); move the arm "
                    "nearer the exercise's start or widen the range of motion",
                    measured[0], measured[1], target.q[0], target.q[1], j + 1, kJointNames[j], q[j],
                    t, below ? "below" : "above", below ? "minimum" : "maximum",
                    below ? rom.position_min : rom.position_max));
            }
        }
    }
    return move;
}

double approachDuration(const Vec2& from, const DesiredState& to, const ApproachSettings& settings,
                        double period) {
    if (!settings.enabled) return 0.0;
    return planQuinticMove(from, to, settings.speed, settings.min_time, period).duration();
}

}  // namespace exo
