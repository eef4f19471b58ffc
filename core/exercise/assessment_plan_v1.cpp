#include "core/exercise/assessment_plan_v1.h"

#include <algorithm>
#include <cmath>

#include "core/exercise/smootherstep.h"

namespace exo {
namespace {

constexpr double kMinRamp = 0.1;       // s, as then
constexpr double kTransitSpeed = 0.3;  // rad/s
constexpr double kMinTransit = 1.0;    // s

}  // namespace

std::vector<AssessmentSegment> assessmentSegmentsV1(const AssessmentOptions& given,
                                                    const std::array<JointLimits, kJoints>& range,
                                                    const Vec2& velocity_limit) {
    AssessmentOptions o = given;
    std::array<double, kJoints> low{}, high{}, held{}, acceleration{};
    double lowest_limit = velocity_limit.minCoeff();
    for (int j = 0; j < kJoints; ++j) {
        low[j] = range[j].position_min + o.margin;
        high[j] = range[j].position_max - o.margin;
        held[j] = 0.5 * (low[j] + high[j]);
        acceleration[j] = kAssessmentAccelerationShare * range[j].acceleration_max;
        lowest_limit = std::min(lowest_limit, range[j].velocity_max);
    }
    o.fast_velocity = std::min(o.fast_velocity, kAssessmentVelocityShare * lowest_limit);
    std::vector<AssessmentSegment> out;
    double now = 0.0;
    Vec2 posture(low[0], held[1]);
    const auto stretch = [&](int j, double to, double speed, AssessmentBand band) {
        const double d = std::fabs(to - posture[j]);
        const double a = acceleration[j];
        double ramp = std::max(kMinRamp, kSmootherStepMaxSlope * speed / a);
        if (d < speed * ramp) {
            speed = std::sqrt(d * a / kSmootherStepMaxSlope);
            ramp = d / speed;
        }
        const double duration = d / speed + ramp;
        out.push_back({j, band, now, now + duration, std::copysign(speed, to - posture[j])});
        now += duration;
        posture[j] = to;
    };
    const auto hold = [&](int j) {
        if (o.hold_s <= 0.0) return;
        out.push_back({j, AssessmentBand::Hold, now, now + o.hold_s, 0.0});
        now += o.hold_s;
    };
    for (int j = 0; j < kJoints; ++j) {
        if (j > 0) {
            Vec2 next = posture;
            next[j - 1] = held[j - 1];
            next[j] = low[j];
            const double distance = (next - posture).cwiseAbs().maxCoeff();
            const double duration =
                std::max(kMinTransit, kSmootherStepMaxSlope * distance / kTransitSpeed);
            out.push_back({-1, AssessmentBand::Transit, now, now + duration, 0.0});
            now += duration;
            posture = next;
        }
        for (int r = 0; r < o.repeats; ++r) {
            for (const double speed : {o.slow_velocity, o.fast_velocity}) {
                const AssessmentBand band =
                    speed == o.slow_velocity ? AssessmentBand::Slow : AssessmentBand::Fast;
                stretch(j, high[j], speed, band);
                hold(j);
                stretch(j, low[j], speed, band);
                hold(j);
            }
        }
    }
    return out;
}

}  // namespace exo
