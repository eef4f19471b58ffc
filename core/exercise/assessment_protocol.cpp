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
constexpr double kNoDistance = 1e-6;   // rad: a stretch or a transit shorter is left out
constexpr int kPiecesPerRepeat = 8;    // slow and fast, there and back, each with its hold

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
    for (int j = 0; j < kJoints; ++j) {
        if (!std::isfinite(end_feel_torque[j]) || !(end_feel_torque[j] > 0.0)) {
            throw std::invalid_argument(fmt::format(
                "assessment.end_feel_torque must be a positive torque per joint, N m (got {} for "
                "the {})",
                end_feel_torque[j], kJointNames[j]));
        }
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
        acceleration_[j] = kAssessmentAccelerationShare * range[j].acceleration_max;
        lowest_limit = std::min(lowest_limit, range[j].velocity_max);
        reached_low_[j] = low_[j];
        reached_high_[j] = high_[j];
    }
    rest_ = Vec2(std::clamp(kAssessmentRestShoulder, low_[0], high_[0]),
                 std::clamp(kAssessmentRestElbow, low_[1], high_[1]));
    options_.fast_velocity =
        std::min(options_.fast_velocity, kAssessmentVelocityShare * lowest_limit);
    if (!(options_.fast_velocity > options_.slow_velocity)) {
        throw std::invalid_argument(fmt::format(
            "the assessment's slow velocity ({} rad/s) is not below its fast velocity once "
            "clamped to {} of the velocity limit ({} rad/s)",
            options_.slow_velocity, kAssessmentVelocityShare, lowest_limit));
    }
    buildSteps();
    // Every plan fits here: replanning on the real-time thread never allocates.
    pieces_.reserve(steps_.size());
    segments_.reserve(steps_.size());
    plan(0, 0, 0.0, rest_);
}

AssessmentProtocol::AssessmentProtocol(const AssessmentProtocol& o)
    : options_(o.options_),
      low_(o.low_),
      high_(o.high_),
      acceleration_(o.acceleration_),
      rest_(o.rest_),
      reached_low_(o.reached_low_),
      reached_high_(o.reached_high_),
      steps_(o.steps_),
      duration_(o.duration()),
      finished_(o.finished()),
      watch_(o.watch_),
      now_(o.now_) {
    pieces_.reserve(steps_.size());
    segments_.reserve(steps_.size());
    pieces_ = o.pieces_;  // within the capacity reserved: no reallocation later
    segments_ = o.segments_;
}

void AssessmentProtocol::buildSteps() {
    using Kind = Step::Kind;
    steps_.reserve(static_cast<std::size_t>(kJoints * (options_.repeats * kPiecesPerRepeat + 1)));
    for (int j = 0; j < kJoints; ++j) {
        if (j > 0) steps_.push_back({Kind::Transit, -1, AssessmentBand::Transit, 0.0});
        for (int r = 0; r < options_.repeats; ++r) {
            for (const AssessmentBand band : {AssessmentBand::Slow, AssessmentBand::Fast}) {
                for (const double direction : {1.0, -1.0}) {
                    steps_.push_back({Kind::Stretch, j, band, direction});
                    if (options_.hold_s > 0.0)
                        steps_.push_back({Kind::Hold, j, AssessmentBand::Hold, 0.0});
                }
            }
        }
    }
}

void AssessmentProtocol::addPiece(const Piece& piece, const AssessmentSegment& segment) {
    pieces_.push_back(piece);
    segments_.push_back(segment);
}

void AssessmentProtocol::plan(std::size_t piece, int first, double start, Vec2 posture) {
    pieces_.resize(piece);  // shrinking never frees: the capacity stays
    segments_.resize(piece);
    for (int k = first; k < static_cast<int>(steps_.size()); ++k) {
        const Step& step = steps_[static_cast<std::size_t>(k)];
        if (step.kind == Step::Kind::Stretch) {
            addStretch(step, k, start, posture);
        } else if (step.kind == Step::Kind::Hold) {
            Piece p;
            p.step = k;
            p.start = start;
            p.duration = options_.hold_s;
            p.from = posture;
            addPiece(p, {step.joint, AssessmentBand::Hold, start, start + p.duration, 0.0});
        } else {  // back to the rest posture for the next joint's block
            const double distance = (rest_ - posture).cwiseAbs().maxCoeff();
            if (distance < kNoDistance) continue;
            Piece p;
            p.step = k;
            p.start = start;
            p.from = posture;
            p.duration = std::max(kMinTransit, kSmootherStepMaxSlope * distance / kTransitSpeed);
            DesiredState end;
            end.q = rest_;
            p.transit = QuinticMove(posture, end, p.duration);
            addPiece(p, {-1, AssessmentBand::Transit, start, start + p.duration, 0.0});
            posture = rest_;
        }
        if (!pieces_.empty()) start = pieces_.back().start + pieces_.back().duration;
    }
    duration_.store(pieces_.empty() ? 0.0 : start, std::memory_order_release);
}

void AssessmentProtocol::addStretch(const Step& step, int index, double start, Vec2& posture) {
    const int j = step.joint;
    const bool slow = step.band == AssessmentBand::Slow;
    const double to = step.direction > 0.0 ? (slow ? high_[j] : reached_high_[j])
                                           : (slow ? low_[j] : reached_low_[j]);
    Piece p;
    p.step = index;
    p.start = start;
    p.joint = j;
    p.from = posture;
    p.distance = to - posture[j];
    const double d = std::fabs(p.distance);
    if (d < kNoDistance || p.distance * step.direction < 0.0) return;  // nothing that way
    const double a = acceleration_[j];
    // The smootherstep's peak slope is 1.875: a ramp of T reaches V with at most 1.875 V / T.
    p.speed = slow ? options_.slow_velocity : options_.fast_velocity;
    p.ramp = std::max(kMinRamp, kSmootherStepMaxSlope * p.speed / a);
    if (d < p.speed * p.ramp) {  // too short to reach the speed: a slower, ramp-only stretch
        p.speed = std::sqrt(d * a / kSmootherStepMaxSlope);
        p.ramp = d / p.speed;
    }
    p.duration = d / p.speed + p.ramp;  // the two ramps cover V T between them
    addPiece(p, {j, step.band, start, start + p.duration, std::copysign(p.speed, p.distance)});
    posture[j] = to;
}

AssessmentProtocol::Motion AssessmentProtocol::motion(const Piece& p,
                                                      double elapsed) const noexcept {
    const double t = std::clamp(elapsed, 0.0, p.duration);
    Motion m;
    if (p.stopped && t >= p.stop_at) {
        // The stop: down from the speed it had over its own ramp.
        const double x = (p.stop_at + p.stop_ramp - t) / p.stop_ramp;
        const SmootherStep r = smootherStep(x);
        m.s = p.stop_covered + p.stop_speed * p.stop_ramp * (0.5 - smootherStepIntegral(x));
        m.v = p.stop_speed * r.r;
        m.a = -p.stop_speed * r.dr / p.stop_ramp;
        return m;
    }
    // As planned: ramp up over T, constant V, ramp down over T; the velocity is V r(t / T).
    const double T = p.ramp;
    const double V = p.speed;
    const double planned = std::fabs(p.distance) / V + T;
    if (t < T) {
        const SmootherStep r = smootherStep(t / T);
        m.s = V * T * smootherStepIntegral(t / T);
        m.v = V * r.r;
        m.a = V * r.dr / T;
    } else if (t <= planned - T) {
        m.s = 0.5 * V * T + V * (t - T);
        m.v = V;
    } else {
        const double x = (planned - t) / T;
        const SmootherStep r = smootherStep(x);
        m.s = std::fabs(p.distance) - V * T * smootherStepIntegral(x);
        m.v = V * r.r;
        m.a = -V * r.dr / T;
    }
    return m;
}

DesiredState AssessmentProtocol::pieceAt(const Piece& p, double elapsed) const noexcept {
    DesiredState d;
    d.q = p.from;
    if (p.joint >= 0) {
        const double sign = p.distance < 0.0 ? -1.0 : 1.0;
        const Motion m = motion(p, elapsed);
        d.q[p.joint] += sign * m.s;
        d.dq[p.joint] = sign * m.v;
        d.ddq[p.joint] = sign * m.a;
        return d;
    }
    if (p.transit.duration() > 0.0) return p.transit.at(std::clamp(elapsed, 0.0, p.duration));
    return d;
}

int AssessmentProtocol::pieceIndex(double t) const noexcept {
    if (pieces_.empty() || t < 0.0) return -1;
    // The last piece starting at or before t.
    const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                                     [](double time, const Piece& p) { return time < p.start; });
    return static_cast<int>(it - pieces_.begin()) - 1;
}

DesiredState AssessmentProtocol::at(double t) const noexcept {
    now_ = t;
    const int i = pieceIndex(t);
    if (i < 0) {
        DesiredState d;
        d.q = pieces_.empty() ? rest_ : pieces_.front().from;
        return d;
    }
    const Piece& p = pieces_[static_cast<std::size_t>(i)];
    return pieceAt(p, t - p.start);
}

Vec2 AssessmentProtocol::endOf(const Piece& p) const noexcept { return pieceAt(p, p.duration).q; }

void AssessmentProtocol::observe(const Vec2& q, const Vec2& dq, const Vec2& torque) noexcept {
    if (watch_ == nullptr) return;
    const double t = now_;
    watch_->observe(q, dq, at(t).ddq, torque);
    if (t >= duration()) {
        finished_.store(true, std::memory_order_release);
        return;
    }
    const int i = pieceIndex(t);
    if (i < 0) return;
    const auto index = static_cast<std::size_t>(i);
    if (index > 0) noteSlowExtent(index - 1);
    const Piece& p = pieces_[index];
    const double elapsed = t - p.start;
    if (p.joint < 0 || p.stopped || elapsed <= 0.0 || elapsed >= p.duration) return;
    if (motion(p, elapsed).v <= 0.0) return;
    if (const auto why = watch_->check(p.joint, p.distance < 0.0 ? -1.0 : 1.0))
        endStretch(index, elapsed, *why);
}

void AssessmentProtocol::noteSlowExtent(std::size_t index) noexcept {
    Piece& p = pieces_[index];
    if (p.joint < 0 || p.extent_noted || segments_[index].band != AssessmentBand::Slow) return;
    p.extent_noted = true;
    const double reached = endOf(p)[p.joint];
    double& limit = p.distance > 0.0 ? reached_high_[p.joint] : reached_low_[p.joint];
    if (limit == reached) return;
    limit = reached;
    // The pieces from the next one on depend on it; those started are planned the same again.
    plan(index + 1, p.step + 1, p.start + p.duration, endOf(p));
}

void AssessmentProtocol::endStretch(std::size_t index, double elapsed, StretchEnd why) noexcept {
    Piece& p = pieces_[index];
    const Motion m = motion(p, elapsed);
    const double ramp = std::max(kMinRamp, kSmootherStepMaxSlope * m.v / acceleration_[p.joint]);
    // Slowing from here would end later or further than the planned end (on its own ramp down
    // already): the plan ends first, never further.
    if (elapsed + ramp >= p.duration || m.s + 0.5 * m.v * ramp >= std::fabs(p.distance)) return;
    p.stopped = true;
    p.stop_at = elapsed;
    p.stop_speed = m.v;
    p.stop_ramp = ramp;
    p.stop_covered = m.s;
    p.duration = elapsed + ramp;
    segments_[index].end = p.start + p.duration;
    segments_[index].ended_by = why;
    noteSlowExtent(index);
    plan(index + 1, p.step + 1, p.start + p.duration, endOf(p));
}

}  // namespace exo
