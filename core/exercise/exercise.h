#pragma once
// A sinusoidal passive exercise: per joint q_d = A + r(t) B sin(omega t + phi), where the
// ramp-in r(t) rises from 0 to 1 over the first `ramp_in` seconds by a quintic smootherstep
// (r = 1 throughout when ramp_in is 0), so the motion grows from rest at A to full amplitude
// with continuous velocity and acceleration.
#include <array>
#include <optional>
#include <string>

#include "core/math/types.h"
#include "core/model/plant_params.h"
#include "core/validation/validation_issue.h"

namespace exo {

struct JointSinusoid {
    double A = 0.0;      // rad, centre
    double B = 0.0;      // rad, amplitude
    double omega = 0.0;  // rad/s
    double phi = 0.0;    // rad
};

struct Exercise {
    std::string name;
    std::array<JointSinusoid, kJoints> joints{};
    double duration = 0.0;  // s
    double ramp_in = 0.0;   // s: the amplitude rises from 0 to B over this time
    // Where the arm starts; the desired trajectory's value at t = 0 when not given.
    std::optional<Vec2> start_position;
};

struct DesiredState {
    Vec2 q = Vec2::Zero();
    Vec2 dq = Vec2::Zero();
    Vec2 ddq = Vec2::Zero();
};

DesiredState desiredAt(const Exercise& exercise, double t) noexcept;
Vec2 startPosition(const Exercise& exercise) noexcept;

// Seed 000, section 5.2: A = (pi/10, pi/4), B = pi/10, omega = (0.4, 0.5) rad/s,
// phi = (0, -pi/2), starting at q = (0, pi/4) at rest; 40 s.
Exercise paperProtocol();

// The names of an exercise's fields in its ValidationIssues (`joint` says which joint).
namespace exercise_field {
inline constexpr const char* kName = "name";
inline constexpr const char* kDuration = "duration";
inline constexpr const char* kRampIn = "ramp_in";
inline constexpr const char* kSinusoid = "sinusoid";  // A, B, omega, phi not finite
inline constexpr const char* kOmega = "omega";
inline constexpr const char* kPosition = "position";          // A +- |B| against the range
inline constexpr const char* kVelocity = "velocity";          // peak |B| omega
inline constexpr const char* kAcceleration = "acceleration";  // peak |B| omega^2
inline constexpr const char* kStartPosition = "start_position";
}  // namespace exercise_field

// Every way the exercise leaves the range of motion or exceeds a velocity or acceleration
// limit (with a ramp-in, bounded over the ramp too: a ramp-in too short for a sinusoid
// that is itself within the limits is a RampInTooShort issue whose limit is the shortest
// ramp-in that would do), and a negative ramp-in or one not shorter than the duration.
ValidationIssues exerciseIssues(const Exercise& exercise,
                                const std::array<JointLimits, kJoints>& limits);
// Throws InvalidInput (a std::invalid_argument) carrying exerciseIssues when there are any.
void validateExercise(const Exercise& exercise, const std::array<JointLimits, kJoints>& limits);

}  // namespace exo
