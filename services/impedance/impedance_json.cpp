// impedanceJson (impedance_estimate.h).
#include "services/impedance/impedance_estimate.h"
#include "services/impedance/not_fitted_text.h"

namespace exo::services {
namespace {

nlohmann::json figureJson(const EstimateFigure& f) {
    return {{"value", f.value}, {"ci_low", f.ci_low}, {"ci_high", f.ci_high}};
}

const char* endKey(StretchEnd e) {
    return e == StretchEnd::EndFeel      ? "end_feel"
           : e == StretchEnd::DriveLimit ? "drive_limit"
                                         : "range";
}

nlohmann::json rangeJson(const std::optional<RangeAtTorque>& r) {
    if (!r) return nullptr;
    const auto end = [](const RangeEnd& e) {
        return nlohmann::json{
            {"angle", e.angle}, {"ended_by", endKey(e.ended_by)}, {"torque", e.torque}};
    };
    return {{"low", end(r->low)},
            {"high", end(r->high)},
            {"range", r->range()},
            {"end_feel_torque", r->end_feel_torque}};
}

}  // namespace

nlohmann::json impedanceJson(const ImpedanceEstimate& estimate) {
    nlohmann::json out;
    for (int j = 0; j < kJoints; ++j) {
        const JointImpedance& f = estimate.joints[j];
        nlohmann::json joint;
        joint["fitted"] = f.fitted;
        // "why_not" stays the English sentence (scripts read it); the code and its figures
        // beside it.
        const db::NotFittedReason why = notFittedReason(f, j);
        const bool reason = why.code != db::NotFittedCode::None;
        joint["why_not"] = reason ? notFittedText(why) : std::string();
        joint["why_not_code"] =
            reason ? nlohmann::json(std::string(db::toKey(why.code))) : nlohmann::json();
        joint["why_not_measured"] =
            reason && db::hasFigures(why.code) ? nlohmann::json(why.measured) : nlohmann::json();
        joint["why_not_needed"] =
            reason && db::hasFigures(why.code) ? nlohmann::json(why.needed) : nlohmann::json();
        joint["why_not_torque"] =
            why.code == db::NotFittedCode::TooStiff ? nlohmann::json(why.torque) : nlohmann::json();
        // The passive range of motion at the end-feel torque (an assessment's; rad, N m).
        joint["range_at_end_feel"] = rangeJson(f.range);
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
