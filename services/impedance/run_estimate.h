#pragma once
// The estimate of a resolved run's log: the exoskeleton's model as its subject wore it, and,
// for an assessment, its segments as it ran them (where each stretch met the patient's
// end-feel) and the rigid arm that tells the torque where a stretch ended. One place for
// `assess`, `session estimate` and the GUI.
#include <vector>

#include "services/impedance/impedance_estimate.h"
#include "services/session/run_request.h"

namespace exo::services {

// `segments`: the assessment's as it ran (SessionReport::segments, or as stored); none: an
// assessment recorded before schema 12, which ran all of its plan (assessment_plan_v1.h).
EstimateOptions estimateOptionsFor(const ResolvedRun& run,
                                   const std::vector<AssessmentSegment>& segments = {});
ImpedanceEstimate estimateRun(const ResolvedRun& run, const MotionLog& log,
                              const std::vector<AssessmentSegment>& segments = {});

}  // namespace exo::services
