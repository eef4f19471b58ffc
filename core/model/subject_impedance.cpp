#include "core/model/subject_impedance.h"

namespace exo {

JointImpedanceTruth impedanceTruth(const PlantParams& plant, const SubjectSpec& subject,
                                   int joint) {
    JointImpedanceTruth t;
    if (!subject.body) return t;  // nobody wears the device: no joint to measure
    const PassiveJoint& p = plant.passive[joint];
    const JointImpedanceSpec& z = subject.impedance[joint];
    t.stiffness = p.stiffness + z.stiffness;
    t.damping = p.damping + z.damping;
    // K1 (q - r1) + K2 (q - r2) = (K1 + K2) (q - (K1 r1 + K2 r2) / (K1 + K2))
    t.rest_angle = t.stiffness > 0.0
                       ? (p.stiffness * p.rest_angle + z.stiffness * z.rest_angle) / t.stiffness
                       : 0.0;
    t.reflex_gain = z.reflex_gain;
    t.reflex_threshold = z.reflex_threshold;
    return t;
}

}  // namespace exo
