#pragma once
// The passive stretch assessment's segments as it ran before it stopped at the patient's
// end-feel (sessions recorded before schema 12 stored none): each joint from the low end of its
// range to the high end and back, the other held mid-range, for the estimate of such a stored
// assessment. Times on the exercise's clock.
#include <array>
#include <vector>

#include "core/exercise/assessment_protocol.h"

namespace exo {

// `options` as stored with the session (the fast velocity clamped as it was then).
std::vector<AssessmentSegment> assessmentSegmentsV1(const AssessmentOptions& options,
                                                    const std::array<JointLimits, kJoints>& range,
                                                    const Vec2& velocity_limit);

}  // namespace exo
