#pragma once
// The approach: before the exercise clock starts, the session moves from the measured
// posture to the exercise's desired state at t = 0 along a QuinticMove, no faster than
// `session.approach_speed` and no shorter than `session.approach_min_time`, so that no
// session starts with a step. Its path is checked against the subject's range of motion
// before the drives are enabled.
#include <array>

#include "core/exercise/quintic_move.h"
#include "core/model/plant_params.h"

namespace exo {

struct ApproachSettings {
    bool enabled = true;    // `session.approach`; off: seed 000's step start
    double speed = 0.2;     // rad/s, the peak joint speed
    double min_time = 1.0;  // s
};

// The approach from `measured` to `target` (the exercise at t = 0), a whole number of
// `period`s long. Throws std::runtime_error naming the joint and the limit when the path
// leaves the range of motion.
QuinticMove planApproach(const Vec2& measured, const DesiredState& target,
                         const ApproachSettings& settings,
                         const std::array<JointLimits, kJoints>& range_of_motion, double period);

// How long the approach takes, in s (0 when it is off): for the GUI's estimate before a
// session, from the exercise's rest posture.
double approachDuration(const Vec2& from, const DesiredState& to, const ApproachSettings& settings,
                        double period);

}  // namespace exo
