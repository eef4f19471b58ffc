#pragma once
// The simulated subject's joint impedance (issue 21), the one place the plant's dynamics
// (simulator and CAN emulator alike) and the estimate's truth take it from:
//   tau_h = -K (q - q0) - B dq - R max(0, |dq| - v_th) sign(dq).
// The reflex term is continuous in dq (zero at |dq| = v_th), only its slope jumps there, so
// the RK4 plant integrates it without chatter.
#include <cmath>

#include "core/model/plant_params.h"

namespace exo {

// The resistance the subject's joint opposes to the motion: the torque the drive must
// supply on top of the rigid arm, i.e. -tau_h.
inline double impedanceTorque(const JointImpedanceSpec& z, double q, double dq) noexcept {
    const double excess = std::fabs(dq) - z.reflex_threshold;
    const double reflex = excess > 0.0 ? z.reflex_gain * std::copysign(excess, dq) : 0.0;
    return z.stiffness * (q - z.rest_angle) + z.damping * dq + reflex;
}

// What a joint of the simulated plant really has: the relaxed joint (PlantParams::passive,
// applied whenever a subject wears the device) plus the subject's impedance, as one spring
// to one rest angle, one damper and the reflex. This is the truth an estimate is checked
// against (the assessment's controller compensates the exoskeleton alone, not the springs).
struct JointImpedanceTruth {
    double stiffness = 0.0;
    double damping = 0.0;
    double rest_angle = 0.0;
    double reflex_gain = 0.0;
    double reflex_threshold = 0.0;
};

JointImpedanceTruth impedanceTruth(const PlantParams& plant, const SubjectSpec& subject, int joint);

}  // namespace exo
