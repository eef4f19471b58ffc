#pragma once
// Gains of the assessment's fixed-gain computed-torque controller (config section
// controller.assessment-pd): a stiff, well-damped PD on the exoskeleton's own inertia, so that
// the arm follows the stretches closely whatever the subject resists.
#include "core/math/types.h"

namespace exo {

struct AssessmentPdParams {
    Vec2 kp = Vec2::Constant(1600.0);  // 1/s^2 (40 rad/s natural frequency)
    Vec2 kd = Vec2::Constant(80.0);    // 1/s (critically damped)

    // Throws std::invalid_argument naming the key and the valid range.
    void validate() const;
    bool operator==(const AssessmentPdParams&) const = default;
};

}  // namespace exo
