#pragma once
// The desired trajectory a resolved run follows: the exercise, the payload arm's line, or
// the passive stretch assessment.
#include <memory>

#include "core/exercise/trajectory.h"
#include "services/session/run_request.h"

namespace exo::services {

std::unique_ptr<Trajectory> makeRunTrajectory(const ResolvedRun& run);

}  // namespace exo::services
