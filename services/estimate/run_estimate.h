#pragma once
// The estimate of a resolved run's log: the exoskeleton's model as its subject wore it, and,
// for an assessment, its protocol's segments. One place for `assess`, `session estimate` and
// the GUI.
#include <vector>

#include "services/estimate/impedance_estimate.h"
#include "services/session/run_request.h"

namespace exo::services {

EstimateOptions estimateOptionsFor(const ResolvedRun& run);
ImpedanceEstimate estimateRun(const ResolvedRun& run, const MotionLog& log);

}  // namespace exo::services
