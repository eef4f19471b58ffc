#include "core/exercise/exercise.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/exercise/smootherstep.h"

namespace exo {

DesiredState desiredAt(const Exercise& exercise, double t) noexcept {
    DesiredState d;
    for (int j = 0; j < kJoints; ++j) {
        const auto& s = exercise.joints[j];
        const double phase = s.omega * t + s.phi;
        const double sn = std::sin(phase);
        const double cs = std::cos(phase);
        d.q[j] = s.A + s.B * sn;
        d.dq[j] = s.B * s.omega * cs;
        d.ddq[j] = -s.B * s.omega * s.omega * sn;
    }
    // Past the ramp-in (or without one) r = 1 and the plain sinusoid above is exact.
    const double T = exercise.ramp_in;
    if (!(T > 0.0) || t >= T) return d;
    // q = A + r w, w = B sin(.): dq = r' w + r w', ddq = r'' w + 2 r' w' + r w''.
    const SmootherStep ramp = smootherStep(t / T);
    const double dr = ramp.dr / T;
    const double ddr = ramp.ddr / (T * T);
    for (int j = 0; j < kJoints; ++j) {
        const double A = exercise.joints[j].A;
        const double w = d.q[j] - A;
        const double dw = d.dq[j];
        const double ddw = d.ddq[j];
        d.q[j] = A + ramp.r * w;
        d.dq[j] = dr * w + ramp.r * dw;
        d.ddq[j] = ddr * w + 2.0 * dr * dw + ramp.r * ddw;
    }
    return d;
}

Vec2 startPosition(const Exercise& exercise) noexcept {
    return exercise.start_position ? *exercise.start_position : desiredAt(exercise, 0.0).q;
}

Exercise paperProtocol() {
    constexpr double pi = std::numbers::pi;
    Exercise e;
    e.name = "paper";
    e.joints[0] = {pi / 10.0, pi / 10.0, 0.4, 0.0};
    e.joints[1] = {pi / 4.0, pi / 10.0, 0.5, -pi / 2.0};
    e.duration = 40.0;
    e.start_position = Vec2(0.0, pi / 4.0);
    return e;
}

namespace {

std::string jointLabel(int j) { return fmt::format("joint {} ({})", j + 1, kJointNames[j]); }

ValidationIssue issue(std::string field, int joint, ValidationRule rule, double value, double limit,
                      std::string message) {
    return {std::move(field), joint, rule, value, limit, std::nullopt, std::move(message)};
}

void checkRampIn(const Exercise& e, ValidationIssues& out) {
    if (!std::isfinite(e.ramp_in) || e.ramp_in < 0.0) {
        out.push_back(issue(
            exercise_field::kRampIn, -1,
            std::isfinite(e.ramp_in) ? ValidationRule::BelowMinimum : ValidationRule::NotFinite,
            e.ramp_in, 0.0,
            fmt::format("exercise '{}': ramp_in must be 0 (no ramp-in) or a "
                        "positive number of seconds (got {})",
                        e.name, e.ramp_in)));
    } else if (e.ramp_in >= e.duration) {
        out.push_back(
            issue(exercise_field::kRampIn, -1, ValidationRule::NotBelow, e.ramp_in, e.duration,
                  fmt::format("exercise '{}': ramp_in {} s must be shorter than the duration {} s",
                              e.name, e.ramp_in, e.duration)));
    }
}

// Peak |dq_d| and |ddq_d| of one joint, bounded over the ramp-in: with r' <= 1.875 / T and
// |r''| <= 5.774 / T^2, |dq| <= |B| (omega + max r') and |ddq| <= |B| (omega^2 + 2 omega
// max r' + max |r''|). Without a ramp-in these are the sinusoid's own peaks.
struct Peaks {
    double velocity;
    double acceleration;
};

Peaks peaksOf(const JointSinusoid& s, double ramp_in) {
    const double b = std::fabs(s.B);
    if (!(ramp_in > 0.0)) return {b * s.omega, b * s.omega * s.omega};
    const double slope = kSmootherStepMaxSlope / ramp_in;
    const double curvature = kSmootherStepMaxCurvature / (ramp_in * ramp_in);
    return {b * (s.omega + slope), b * (s.omega * s.omega + 2.0 * s.omega * slope + curvature)};
}

// The shortest ramp-in whose bounds above stay within the limits (the sinusoid's own
// peaks being within them): solve each bound for T.
double shortestRampIn(const JointSinusoid& s, const JointLimits& lim) {
    const double b = std::fabs(s.B);
    if (!(b > 0.0)) return 0.0;
    const double w = s.omega;
    const double for_velocity = b * kSmootherStepMaxSlope / (lim.velocity_max - b * w);
    // b C u^2 + 2 b w S u + (b w^2 - a_max) <= 0 with u = 1 / T.
    const double qa = b * kSmootherStepMaxCurvature;
    const double qb = 2.0 * b * w * kSmootherStepMaxSlope;
    const double qc = b * w * w - lim.acceleration_max;
    const double u = (-qb + std::sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa);
    return std::max(for_velocity, 1.0 / u);
}

void checkJoint(const Exercise& exercise, int j, const JointLimits& lim, ValidationIssues& out) {
    const auto& s = exercise.joints[j];
    const std::string who = fmt::format("exercise '{}', {}", exercise.name, jointLabel(j));
    if (!std::isfinite(s.A) || !std::isfinite(s.B) || !std::isfinite(s.omega) ||
        !std::isfinite(s.phi)) {
        out.push_back(issue(exercise_field::kSinusoid, j, ValidationRule::NotFinite, 0.0, 0.0,
                            who + ": A, B, omega and phi must be finite numbers"));
        return;
    }
    if (s.omega < 0.0) {
        out.push_back(issue(exercise_field::kOmega, j, ValidationRule::BelowMinimum, s.omega, 0.0,
                            fmt::format("{}: omega must be zero or positive (got {} rad/s); use "
                                        "phi for the phase",
                                        who, s.omega)));
        return;
    }
    const double amplitude = std::fabs(s.B);
    const double lowest = s.A - amplitude;
    const double highest = s.A + amplitude;
    if (lowest < lim.position_min) {
        out.push_back(issue(exercise_field::kPosition, j, ValidationRule::BelowMinimum, lowest,
                            lim.position_min,
                            fmt::format("{}: the desired angle goes down to {:.4f} rad (A - |B|), "
                                        "below the range-of-motion minimum {:.4f} rad",
                                        who, lowest, lim.position_min)));
    }
    if (highest > lim.position_max) {
        out.push_back(issue(exercise_field::kPosition, j, ValidationRule::AboveMaximum, highest,
                            lim.position_max,
                            fmt::format("{}: the desired angle goes up to {:.4f} rad (A + |B|), "
                                        "above the range-of-motion maximum {:.4f} rad",
                                        who, highest, lim.position_max)));
    }
    const Peaks plain = peaksOf(s, 0.0);
    const Peaks ramped = peaksOf(s, exercise.ramp_in);
    const bool fast = plain.velocity > lim.velocity_max;
    const bool brisk = plain.acceleration > lim.acceleration_max;
    if (fast) {
        out.push_back(issue(exercise_field::kVelocity, j, ValidationRule::AboveMaximum,
                            plain.velocity, lim.velocity_max,
                            fmt::format("{}: peak desired velocity |B| omega = {:.4f} rad/s "
                                        "exceeds the velocity limit {:.4f} rad/s",
                                        who, plain.velocity, lim.velocity_max)));
    }
    if (brisk) {
        out.push_back(issue(exercise_field::kAcceleration, j, ValidationRule::AboveMaximum,
                            plain.acceleration, lim.acceleration_max,
                            fmt::format("{}: peak desired acceleration |B| omega^2 = {:.4f} "
                                        "rad/s^2 exceeds the acceleration limit {:.4f} rad/s^2",
                                        who, plain.acceleration, lim.acceleration_max)));
    }
    // Only the ramp-in is at fault when the full sinusoid itself is within the limits.
    if (!fast && !brisk &&
        (ramped.velocity > lim.velocity_max || ramped.acceleration > lim.acceleration_max)) {
        const bool by_speed = ramped.velocity > lim.velocity_max;
        const std::string what =
            by_speed ? fmt::format(
                           "velocity may reach {:.4f} rad/s, above the velocity limit "
                           "{:.4f} rad/s",
                           ramped.velocity, lim.velocity_max)
                     : fmt::format(
                           "acceleration may reach {:.4f} rad/s^2, above the "
                           "acceleration limit {:.4f} rad/s^2",
                           ramped.acceleration, lim.acceleration_max);
        out.push_back(issue(exercise_field::kRampIn, j, ValidationRule::RampInTooShort,
                            exercise.ramp_in, shortestRampIn(s, lim),
                            fmt::format("{}: over the ramp_in of {} s the desired {}; make "
                                        "ramp_in longer",
                                        who, exercise.ramp_in, what)));
    }
    if (exercise.start_position) {
        const double q0 = (*exercise.start_position)[j];
        if (!std::isfinite(q0) || q0 < lim.position_min || q0 > lim.position_max) {
            ValidationIssue i = issue(
                exercise_field::kStartPosition, j, ValidationRule::OutOfRange, q0, lim.position_min,
                fmt::format("{}: start position {:.4f} rad is outside the range of motion "
                            "[{:.4f}, {:.4f}] rad",
                            who, q0, lim.position_min, lim.position_max));
            i.limit_high = lim.position_max;
            out.push_back(std::move(i));
        }
    }
}

}  // namespace

ValidationIssues exerciseIssues(const Exercise& exercise,
                                const std::array<JointLimits, kJoints>& limits) {
    ValidationIssues out;
    if (!std::isfinite(exercise.duration) || exercise.duration <= 0.0) {
        out.push_back(issue(exercise_field::kDuration, -1, ValidationRule::NotPositive,
                            exercise.duration, 0.0,
                            fmt::format("exercise '{}': duration must be a positive number of "
                                        "seconds (got {})",
                                        exercise.name, exercise.duration)));
        return out;  // the ramp-in and the peaks are measured against it
    }
    checkRampIn(exercise, out);
    for (int j = 0; j < kJoints; ++j) checkJoint(exercise, j, limits[j], out);
    return out;
}

void validateExercise(const Exercise& exercise, const std::array<JointLimits, kJoints>& limits) {
    throwIfAny(exerciseIssues(exercise, limits));
}

}  // namespace exo
