#include "services/impedance/run_estimate.h"

#include "core/exercise/assessment_plan_v1.h"
#include "core/exercise/end_feel_watch.h"

namespace exo::services {

EstimateOptions estimateOptionsFor(const ResolvedRun& run,
                                   const std::vector<AssessmentSegment>& segments) {
    EstimateOptions o;
    if (!run.isAssessment()) return o;
    const AssessmentProtocol plan = assessmentProtocol(run);
    // None stored: an assessment recorded before schema 12, which ran all of its first plan.
    o.segments = !segments.empty()
                     ? segments
                     : assessmentSegmentsV1(*run.assessment, run.range_of_motion,
                                            run.config_file.session.safety.velocity_limit);
    EndFeelSettings end_feel{EndFeelWatch::rigidArm(run.plant.params, run.plant.subject),
                             run.assessment->end_feel_torque,
                             {},
                             {}};
    for (int j = 0; j < kJoints; ++j) {
        end_feel.low[static_cast<std::size_t>(j)] = plan.lowEnd(j);
        end_feel.high[static_cast<std::size_t>(j)] = plan.highEnd(j);
    }
    o.end_feel = std::move(end_feel);
    return o;
}

ImpedanceEstimate estimateRun(const ResolvedRun& run, const MotionLog& log,
                              const std::vector<AssessmentSegment>& segments) {
    return estimateImpedance(log, ArmDynamics::exoAlone(run.plant.params, run.plant.subject),
                             estimateOptionsFor(run, segments));
}

}  // namespace exo::services
