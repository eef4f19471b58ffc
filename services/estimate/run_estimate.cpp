#include "services/estimate/run_estimate.h"

namespace exo::services {

EstimateOptions estimateOptionsFor(const ResolvedRun& run) {
    EstimateOptions o;
    if (run.isAssessment()) o.segments = assessmentProtocol(run).segments();
    return o;
}

ImpedanceEstimate estimateRun(const ResolvedRun& run, const MotionLog& log) {
    return estimateImpedance(log, ArmDynamics::exoAlone(run.plant.params, run.plant.subject),
                             estimateOptionsFor(run));
}

}  // namespace exo::services
