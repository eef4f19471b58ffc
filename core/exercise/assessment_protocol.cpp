#include "core/exercise/assessment_protocol.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/exercise/smootherstep.h"

namespace exo {
namespace {

// The stretched interval a joint must keep, at least, once the margins are off.
constexpr double kMinStretch = 0.3;    // rad
constexpr double kMinRamp = 0.1;       // s of velocity ramp at each end of a stretch
constexpr double kTransitSpeed = 0.3;  // rad/s peak, between the two joints' blocks
constexpr double kMinTransit = 1.0;    // s

void requireFinitePositive(double value, const char* name, const char* unit) {
    if (!std::isfinite(value) || value <= 0.0) {
        throw std::invalid_argument(fmt::format(
            "assessment {} must be a positive number of {} (got {})", name, unit, value));
    }
}

// The integral of the smootherstep from 0 to x: x^6 - 3x^5 + 5x^4 / 2 (1/2 at x = 1).
double smootherStepIntegral(double x) noexcept {
    const double c = std::clamp(x, 0.0, 1.0);
    const double c4 = c * c * c * c;
    return c4 * (c * (c - 3.0) + 2.5);
}

}  // namespace

void AssessmentOptions::validate() const {
    requireFinitePositive(slow_velocity, "slow_velocity", "rad/s");
    requireFinitePositive(fast_velocity, "fast_velocity", "rad/s");
    if (!(fast_velocity > slow_velocity)) {
        throw std::invalid_argument(fmt::format(
            "assessment fast_velocity ({} rad/s) must be above slow_velocity ({} rad/s)",
            fast_velocity, slow_velocity));
    }
    if (!std::isfinite(hold_s) || hold_s < 0.0 || hold_s > 60.0) {
        throw std::invalid_argument(
            fmt::format("assessment hold_s must be between 0 and 60 s (got {})", hold_s));
    }
    if (repeats < 1 || repeats > 20) {
        throw std::invalid_argument(
            fmt::format("assessment repeats must be between 1 and 20 (got {})", repeats));
    }
    if (!std::isfinite(margin) || margin < 0.0 || margin > 1.0) {
        throw std::invalid_argument(
            fmt::format("assessment margin must be between 0 and 1 rad (got {})", margin));
    }
}

const char* toString(AssessmentBand band) noexcept {
    switch (band) {
        case AssessmentBand::Slow:
            return "slow";
        case AssessmentBand::Fast:
            return "fast";
        case AssessmentBand::Hold:
            return "hold";
        case AssessmentBand::Transit:
            return "transit";
    }
    return "?";
}

AssessmentProtocol::AssessmentProtocol(const AssessmentOptions& options,
                                       const std::array<JointLimits, kJoints>& range,
                                       const Vec2& velocity_limit)
    : options_(options) {
    options_.validate();
    double lowest_limit = velocity_limit.minCoeff();
    for (int j = 0; j < kJoints; ++j) {
        low_[j] = range[j].position_min + options_.margin;
        high_[j] = range[j].position_max - options_.margin;
        if (!(high_[j] - low_[j] >= kMinStretch)) {
            throw std::invalid_argument(fmt::format(
                "the {}'s range [{}, {}] rad less the assessment margin of {} rad at each end "
                "leaves less than {} rad to stretch through: widen the range or lower the margin",
                kJointNames[j], range[j].position_min, range[j].position_max, options_.margin,
                kMinStretch));
        }
        held_[j] = 0.5 * (low_[j] + high_[j]);
        acceleration_[j] = kAssessmentAccelerationShare * range[j].acceleration_max;
        lowest_limit = std::min(lowest_limit, range[j].velocity_max);
    }
    options_.fast_velocity =
        std::min(options_.fast_velocity, kAssessmentVelocityShare * lowest_limit);
    if (!(options_.fast_velocity > options_.slow_velocity)) {
        throw std::invalid_argument(fmt::format(
            "the assessment's slow velocity ({} rad/s) is not below its fast velocity once "
            "clamped to {} of the velocity limit ({} rad/s)",
            options_.slow_velocity, kAssessmentVelocityShare, lowest_limit));
    }
    // The shoulder's block first (the elbow held mid-range), then the elbow's (the shoulder
    // held mid-range); each joint starts at its low end.
    start_ = Vec2(low_[0], held_[1]);
    posture_ = start_;
    for (int j = 0; j < kJoints; ++j) {
        if (j > 0) {
            Vec2 next = posture_;
            next[j - 1] = held_[j - 1];
            next[j] = low_[j];
            addTransit(next);
        }
        for (int r = 0; r < options_.repeats; ++r) {
            for (const double speed : {options_.slow_velocity, options_.fast_velocity}) {
                const AssessmentBand band =
                    speed == options_.slow_velocity ? AssessmentBand::Slow : AssessmentBand::Fast;
                addStretch(j, high_[j], speed, band);
                addHold(j);
                addStretch(j, low_[j], speed, band);
                addHold(j);
            }
        }
    }
}

void AssessmentProtocol::addStretch(int joint, double to, double speed, AssessmentBand band) {
    Piece p;
    p.start = duration_;
    p.joint = joint;
    p.from = posture_;
    p.distance = to - posture_[joint];
    const double d = std::fabs(p.distance);
    const double a = acceleration_[joint];
    // The smootherstep's peak slope is 1.875: a ramp of T reaches V with at most 1.875 V / T.
    p.speed = speed;
    p.ramp = std::max(kMinRamp, kSmootherStepMaxSlope * speed / a);
    if (d < p.speed * p.ramp) {  // too short to reach the speed: a slower, ramp-only stretch
        p.speed = std::sqrt(d * a / kSmootherStepMaxSlope);
        p.ramp = d / p.speed;
    }
    p.duration = d / p.speed + p.ramp;  // the two ramps cover V T between them
    pieces_.push_back(p);
    segments_.push_back(
        {joint, band, p.start, p.start + p.duration, std::copysign(p.speed, p.distance)});
    duration_ += p.duration;
    posture_[joint] = to;
}

void AssessmentProtocol::addHold(int joint) {
    if (options_.hold_s <= 0.0) return;
    Piece p;
    p.start = duration_;
    p.duration = options_.hold_s;
    p.from = posture_;
    pieces_.push_back(p);
    segments_.push_back({joint, AssessmentBand::Hold, p.start, p.start + p.duration, 0.0});
    duration_ += p.duration;
}

void AssessmentProtocol::addTransit(const Vec2& to) {
    Piece p;
    p.start = duration_;
    p.from = posture_;
    const double distance = (to - posture_).cwiseAbs().maxCoeff();
    p.duration = std::max(kMinTransit, kSmootherStepMaxSlope * distance / kTransitSpeed);
    DesiredState end;
    end.q = to;
    p.transit = QuinticMove(posture_, end, p.duration);
    pieces_.push_back(p);
    segments_.push_back({-1, AssessmentBand::Transit, p.start, p.start + p.duration, 0.0});
    duration_ += p.duration;
    posture_ = to;
}

DesiredState AssessmentProtocol::stretchAt(const Piece& p, double elapsed) const noexcept {
    // |s(t)|: ramp up over T, constant V, ramp down over T; the velocity is V r(t / T).
    const double T = p.ramp;
    const double V = p.speed;
    const double t = std::clamp(elapsed, 0.0, p.duration);
    const double sign = p.distance < 0.0 ? -1.0 : 1.0;
    double s = 0.0, v = 0.0, acc = 0.0;
    if (t < T) {
        const SmootherStep r = smootherStep(t / T);
        s = V * T * smootherStepIntegral(t / T);
        v = V * r.r;
        acc = V * r.dr / T;
    } else if (t <= p.duration - T) {
        s = 0.5 * V * T + V * (t - T);
        v = V;
    } else {
        const double x = (p.duration - t) / T;
        const SmootherStep r = smootherStep(x);
        s = std::fabs(p.distance) - V * T * smootherStepIntegral(x);
        v = V * r.r;
        acc = -V * r.dr / T;
    }
    DesiredState d;
    d.q = p.from;
    d.q[p.joint] += sign * s;
    d.dq[p.joint] = sign * v;
    d.ddq[p.joint] = sign * acc;
    return d;
}

DesiredState AssessmentProtocol::at(double t) const noexcept {
    DesiredState d;
    if (pieces_.empty() || t <= 0.0) {
        d.q = start_;
        return d;
    }
    // The last piece starting at or before t.
    const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                                     [](double time, const Piece& p) { return time < p.start; });
    const Piece& p = *(it - 1);
    const double elapsed = t - p.start;
    if (p.joint >= 0) return stretchAt(p, elapsed);
    if (p.transit.duration() > 0.0) return p.transit.at(elapsed);
    d.q = p.from;
    return d;
}

}  // namespace exo
