// impedanceJson (impedance_estimate.h).
#include "services/estimate/impedance_estimate.h"

namespace exo::services {
namespace {

nlohmann::json figureJson(const EstimateFigure& f) {
    return {{"value", f.value}, {"ci_low", f.ci_low}, {"ci_high", f.ci_high}};
}

}  // namespace

nlohmann::json impedanceJson(const ImpedanceEstimate& estimate) {
    nlohmann::json out;
    for (int j = 0; j < kJoints; ++j) {
        const JointImpedance& f = estimate.joints[j];
        nlohmann::json joint;
        joint["fitted"] = f.fitted;
        joint["why_not"] = f.why_not;
        joint["stiffness"] = figureJson(f.stiffness);
        joint["damping"] = figureJson(f.damping);
        joint["rest_angle"] = figureJson(f.rest_angle);
        joint["reflex_gain"] = figureJson(f.reflex_gain);
        joint["reflex_threshold"] = figureJson(f.reflex_threshold);
        joint["reflex_threshold"]["identified"] = f.threshold_identified;
        joint["r2"] = f.r2;
        joint["catch_angle"] = f.catch_angle ? nlohmann::json(*f.catch_angle) : nlohmann::json();
        joint["samples"] = f.samples;
        joint["single_speed_band"] = f.single_speed_band;
        out[kJointNames[j]] = joint;
    }
    out["from_assessment"] = estimate.from_assessment;
    return out;
}

}  // namespace exo::services
