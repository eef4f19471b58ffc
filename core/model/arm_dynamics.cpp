#include "core/model/arm_dynamics.h"

#include "core/model/subject_impedance.h"

#include <cmath>

#include <Eigen/LU>

namespace exo {
namespace {

struct LinkMass {
    double mass = 0.0;
    double first_moment = 0.0;   // about the proximal joint
    double inertia_joint = 0.0;  // about the proximal joint
};

LinkMass combine(const ExoLink& exo, const Segment* body) {
    LinkMass link;
    link.mass = exo.mass;
    link.first_moment = exo.mass * exo.com;
    link.inertia_joint = exo.inertia_com + exo.mass * exo.com * exo.com;
    if (body != nullptr) {
        link.mass += body->mass;
        link.first_moment += body->mass * body->com;
        link.inertia_joint += body->inertia_com + body->mass * body->com * body->com;
    }
    return link;
}

}  // namespace

LumpedArm lumpArm(const PlantParams& plant, const std::optional<Anthropometry>& subject,
                  double segment_mass_scale) {
    std::optional<ArmSegments> segments;
    if (subject) segments = armSegmentsFromAnthropometry(*subject);
    if (segments) {
        for (Segment* s : {&segments->upper_arm, &segments->forearm_hand}) {
            s->mass *= segment_mass_scale;
            s->inertia_com *= segment_mass_scale;
        }
    }
    const LinkMass link1 = combine(plant.links[0], segments ? &segments->upper_arm : nullptr);
    const LinkMass link2 = combine(plant.links[1], segments ? &segments->forearm_hand : nullptr);
    LumpedArm arm;
    // The exoskeleton's upper link slides to the subject's upper-arm length (as on the
    // ULEL), so the elbow joints stay aligned.
    arm.l1 = segments ? segments->upper_arm.length : plant.links[0].length;
    arm.m1c1 = link1.first_moment;
    arm.m2 = link2.mass;
    arm.m2c2 = link2.first_moment;
    arm.j1 = link1.inertia_joint;
    arm.j2 = link2.inertia_joint;
    arm.rotor = Vec2(plant.actuators[0].reflectedInertia(), plant.actuators[1].reflectedInertia());
    return arm;
}

ArmDynamics::ArmDynamics(const PlantParams& plant, const std::optional<Anthropometry>& subject)
    : ArmDynamics(lumpArm(plant, subject), plant, subject.has_value()) {}

ArmDynamics::ArmDynamics(const LumpedArm& arm, const PlantParams& plant, bool has_subject)
    : arm_(arm),
      gravity_(plant.gravity),
      has_subject_(has_subject),
      friction_(plant.friction),
      passive_(plant.passive) {}

ArmDynamics::ArmDynamics(const PlantParams& plant, const SubjectSpec& subject)
    : ArmDynamics(lumpArm(plant, subject.body, subject.segment_mass_scale), plant,
                  subject.body.has_value()) {
    if (!has_subject_) return;  // nobody wears the device: no joint impedance
    impedance_ = subject.impedance;
    for (const auto& z : impedance_) has_impedance_ = has_impedance_ || !z.isZero();
}

ArmDynamics ArmDynamics::exoAlone(const PlantParams& plant, const SubjectSpec& subject) {
    LumpedArm arm = lumpArm(plant, std::nullopt);
    arm.l1 = lumpArm(plant, subject.body).l1;
    return ArmDynamics(arm, plant, false);
}

Mat2 ArmDynamics::inertia(const Vec2& q) const noexcept {
    const double c2 = std::cos(q[1]);
    const double coupling = arm_.m2c2 * arm_.l1 * c2;
    Mat2 m;
    m(0, 0) = arm_.j1 + arm_.j2 + arm_.m2 * arm_.l1 * arm_.l1 + 2.0 * coupling + arm_.rotor[0];
    m(0, 1) = arm_.j2 + coupling;
    m(1, 0) = m(0, 1);
    m(1, 1) = arm_.j2 + arm_.rotor[1];
    return m;
}

Mat2 ArmDynamics::coriolis(const Vec2& q, const Vec2& dq) const noexcept {
    const double h = arm_.m2c2 * arm_.l1 * std::sin(q[1]);
    Mat2 c;
    c(0, 0) = -h * dq[1];
    c(0, 1) = -h * (dq[0] + dq[1]);
    c(1, 0) = h * dq[0];
    c(1, 1) = 0.0;
    return c;
}

Vec2 ArmDynamics::potentialTorque(const Vec2& q) const noexcept {
    const double s1 = std::sin(q[0]);
    const double s12 = std::sin(q[0] + q[1]);
    Vec2 p(gravity_ * ((arm_.m1c1 + arm_.m2 * arm_.l1) * s1 + arm_.m2c2 * s12),
           gravity_ * arm_.m2c2 * s12);
    if (has_subject_) {
        for (int j = 0; j < kJoints; ++j) {
            p[j] += passive_[j].stiffness * (q[j] - passive_[j].rest_angle);
        }
    }
    if (has_impedance_) {
        for (int j = 0; j < kJoints; ++j) p[j] += impedanceTorque(impedance_[j], q[j], 0.0);
    }
    return p;
}

Vec2 ArmDynamics::dissipation(const Vec2& dq) const noexcept {
    Vec2 d;
    for (int j = 0; j < kJoints; ++j) {
        const auto& f = friction_[j];
        d[j] = f.viscous * dq[j] + f.coulomb * std::tanh(dq[j] / f.smoothing_velocity);
        if (has_subject_) d[j] += passive_[j].damping * dq[j];
        if (has_impedance_) d[j] += impedanceTorque(impedance_[j], impedance_[j].rest_angle, dq[j]);
    }
    return d;
}

Vec2 ArmDynamics::acceleration(const Vec2& q, const Vec2& dq, const Vec2& tau) const noexcept {
    const Vec2 rhs = tau - coriolis(q, dq) * dq - potentialTorque(q) - dissipation(dq);
    return inertia(q).inverse() * rhs;  // closed-form 2x2 inverse
}

double ArmDynamics::kineticEnergy(const Vec2& q, const Vec2& dq) const noexcept {
    return 0.5 * dq.dot(inertia(q) * dq);
}

double ArmDynamics::potentialEnergy(const Vec2& q) const noexcept {
    // Heights measured upwards: the hanging arm (q = 0) is the lowest point.
    double v = gravity_ * ((arm_.m1c1 + arm_.m2 * arm_.l1) * (1.0 - std::cos(q[0])) +
                           arm_.m2c2 * (1.0 - std::cos(q[0] + q[1])));
    if (has_subject_) {
        for (int j = 0; j < kJoints; ++j) {
            const double stretch = q[j] - passive_[j].rest_angle;
            v += 0.5 * passive_[j].stiffness * stretch * stretch;
        }
    }
    if (has_impedance_) {
        for (int j = 0; j < kJoints; ++j) {
            const double stretch = q[j] - impedance_[j].rest_angle;
            v += 0.5 * impedance_[j].stiffness * stretch * stretch;
        }
    }
    return v;
}

}  // namespace exo
