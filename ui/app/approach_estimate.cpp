#include "ui/app/approach_estimate.h"

#include <algorithm>
#include <cmath>

namespace exo::ui {
namespace {

// The runtime's defaults until its own approach phase lands (core/runtime/approach.h).
constexpr double kApproachSpeed = 0.2;  // rad/s, the quintic's peak joint velocity
constexpr double kApproachMinTime = 1.0;

}  // namespace

double approachSeconds(const services::ResolvedRun& run) {
    const Vec2 from = startPosition(run.exercise);
    const Vec2 to = desiredAt(run.exercise, 0.0).q;
    // A quintic from rest to rest peaks at 15/8 of the mean velocity.
    const double distance = (to - from).cwiseAbs().maxCoeff();
    return std::max(kApproachMinTime, 1.875 * distance / kApproachSpeed);
}

}  // namespace exo::ui
