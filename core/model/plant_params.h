#pragma once
// Parameters of the simulated exoskeleton + subject plant (DESIGN.md section 5).
// The ULEL's parameters are not published: the defaults below are nominal values
// for a geared 2-DOF upper-limb exoskeleton with Maxon RE40-class motors, chosen so
// that the actuators can carry a 95 kg subject's arm with margin. Every value is
// configurable (resources/config/default.yaml, section "plant").
#include <array>
#include <optional>
#include <string>

#include "core/math/types.h"
#include "core/model/body_segments.h"

namespace exo {

struct ExoLink {
    double mass = 0.0;         // kg
    double com = 0.0;          // m from the proximal joint
    double inertia_com = 0.0;  // kg m^2 about the CoM
    double length = 0.0;       // m (link 1: shoulder to elbow, used when no subject)

    bool operator==(const ExoLink&) const = default;
};

// Motor + gearbox + amplifier of one joint. Joint torque = kt * N * efficiency * current.
struct JointActuator {
    double torque_constant = 0.0302;  // N m / A (motor side)
    double gear_ratio = 160.0;
    double efficiency = 0.72;
    double current_limit = 12.0;     // A, the amplifier's limit
    double rotor_inertia = 1.34e-5;  // kg m^2, motor side

    double torquePerAmp() const { return torque_constant * gear_ratio * efficiency; }
    double torqueLimit() const { return torquePerAmp() * current_limit; }
    double reflectedInertia() const { return rotor_inertia * gear_ratio * gear_ratio; }

    bool operator==(const JointActuator&) const = default;
};

// Gearbox friction: viscous plus Coulomb, the sign function smoothed by tanh(v / v_s).
struct JointFriction {
    double viscous = 0.0;              // N m s / rad
    double coulomb = 0.0;              // N m
    double smoothing_velocity = 0.01;  // rad/s

    bool operator==(const JointFriction&) const = default;
};

// The relaxed subject joint: a spring to a rest angle and a damper.
struct PassiveJoint {
    double stiffness = 0.0;   // N m / rad
    double damping = 0.0;     // N m s / rad
    double rest_angle = 0.0;  // rad

    bool operator==(const PassiveJoint&) const = default;
};

struct JointLimits {
    double position_min = 0.0;      // rad
    double position_max = 0.0;      // rad
    double velocity_max = 0.0;      // rad/s
    double acceleration_max = 0.0;  // rad/s^2

    bool operator==(const JointLimits&) const = default;
};

// The device's mechanical end stop of a joint: a stiff spring with a damper beyond each
// end (one-sided: it pushes, never pulls), just outside the range of motion, so that
// only a runaway or a homing against the stop reaches it (safety trips first).
struct MechanicalStop {
    double position_min = 0.0;  // rad
    double position_max = 0.0;  // rad
    double stiffness = 0.0;     // N m / rad, 0: no stop
    double damping = 0.0;       // N m s / rad, while in contact

    bool operator==(const MechanicalStop&) const = default;
};

struct SensorParams {
    double encoder_counts_per_motor_rev = 2000.0;  // 500-line encoder, quadrature
    double velocity_filter_cutoff_hz = 50.0;       // first-order low-pass on the difference
    double velocity_noise_sigma = 0.0;             // rad/s, Gaussian, added to the estimate

    bool operator==(const SensorParams&) const = default;
};

// External disturbance torque: offset + amplitude * sin(2 pi f (t - start)) for t >= start.
struct Disturbance {
    Vec2 offset = Vec2::Zero();     // N m
    Vec2 amplitude = Vec2::Zero();  // N m
    double frequency_hz = 0.0;
    double start_time = 0.0;  // s

    bool active() const { return !offset.isZero() || !amplitude.isZero(); }

    bool operator==(const Disturbance&) const = default;
};

struct PlantParams {
    std::array<ExoLink, kJoints> links{{{1.6, 0.14, 0.015, 0.30}, {1.0, 0.12, 0.006, 0.28}}};
    std::array<JointActuator, kJoints> actuators{
        {{0.0302, 160.0, 0.72, 12.0, 1.34e-5}, {0.0302, 100.0, 0.72, 12.0, 1.34e-5}}};
    std::array<JointFriction, kJoints> friction{{{0.3, 0.6, 0.01}, {0.2, 0.4, 0.01}}};
    // Relaxed-joint torque of the subject (applied only when a subject wears the device).
    std::array<PassiveJoint, kJoints> passive{{{10.8, 0.76, 0.0}, {8.7, 0.61, 0.0}}};
    std::array<JointLimits, kJoints> limits{{{-0.5, 2.6, 2.0, 10.0}, {0.0, 2.4, 2.0, 10.0}}};
    // 0.2 rad outside the range of motion: the safety margin (0.1 rad) trips first.
    std::array<MechanicalStop, kJoints> stops{
        {{-0.70, 2.80, 3000.0, 30.0}, {-0.20, 2.60, 3000.0, 30.0}}};
    SensorParams sensor;
    Disturbance disturbance;
    double gravity = 9.81;  // m/s^2
    int substeps = 4;       // RK4 sub-steps per control period

    // Throws std::invalid_argument naming the first bad field, its value and what is valid.
    void validate() const;
    Vec2 torqueLimits() const;
    bool operator==(const PlantParams&) const = default;
};

// A simulated subject's joint impedance on top of the relaxed joint (PlantParams::passive):
//   tau_h = -K (q - q0) - B dq - R max(0, |dq| - v_th) sign(dq)
// (core/model/subject_impedance.h). All zero: no extra term, today's subjects bit for bit.
struct JointImpedanceSpec {
    double stiffness = 0.0;         // K, N m / rad
    double damping = 0.0;           // B, N m s / rad
    double rest_angle = 0.0;        // q0, rad
    double reflex_gain = 0.0;       // R, N m s / rad above the threshold speed
    double reflex_threshold = 0.0;  // v_th, rad/s

    bool isZero() const noexcept {
        return stiffness == 0.0 && damping == 0.0 && reflex_gain == 0.0;
    }
    bool operator==(const JointImpedanceSpec&) const = default;
};

// Who wears the exoskeleton: nobody, or a subject described by mass and height, with (for
// a simulated subject, from a subject file) a joint impedance per joint.
struct SubjectSpec {
    std::string label = "exo";
    std::optional<Anthropometry> body;
    std::array<JointImpedanceSpec, kJoints> impedance{};
    // A simulated subject's segments weigh this many times what Winter's tables give for their
    // mass and height (a subject file's `segment_mass_scale`): what every model built from the
    // tables (the arm's hold, the estimates) gets wrong about a real person.
    double segment_mass_scale = 1.0;
};

// "exo", "s1" (72 kg, 1.69 m), "s2" (95 kg, 1.88 m) or "MASS:HEIGHT" (e.g. 80:1.75).
// Throws std::invalid_argument with the accepted forms when the text is none of them.
// A subject file (FILE.yaml, with an impedance) is read by parseSubjectOrFile
// (core/config/subject_file.h): the core does not read YAML.
SubjectSpec parseSubject(const std::string& text);

// The whole text as a (real) number, e.g. "2.5"; nothing when any character is left over.
std::optional<double> parseNumberText(const std::string& text);

}  // namespace exo
