#include "services/session/run_trajectory.h"

#include "core/exercise/line_trajectory.h"

namespace exo::services {

std::unique_ptr<Trajectory> makeRunTrajectory(const ResolvedRun& run) {
    if (run.isAssessment()) return std::make_unique<AssessmentProtocol>(assessmentProtocol(run));
    if (run.line_trajectory) return std::make_unique<LineTrajectory>();
    return std::make_unique<ExerciseTrajectory>(run.exercise);
}

}  // namespace exo::services
