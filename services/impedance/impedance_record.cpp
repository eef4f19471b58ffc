#include "services/impedance/impedance_record.h"

#include "services/impedance/not_fitted_text.h"

namespace exo::services {
namespace {

db::StoredFigure stored(const EstimateFigure& f) { return {f.value, f.ci_low, f.ci_high}; }

db::StoredRangeEnd stored(const RangeEnd& e) { return {e.angle, e.ended_by, e.torque}; }

}  // namespace

db::StoredImpedance storedImpedance(std::int64_t session_id, const ImpedanceEstimate& e) {
    db::StoredImpedance s;
    s.session_id = session_id;
    s.from_assessment = e.from_assessment;
    s.estimator_version = kImpedanceEstimatorVersion;
    for (int j = 0; j < kJoints; ++j) {
        const JointImpedance& from = e.joints[static_cast<std::size_t>(j)];
        db::StoredJointImpedance& to = s.joints[static_cast<std::size_t>(j)];
        to.fitted = from.fitted;
        to.reason = notFittedReason(from, j);
        to.why_not = notFittedText(to.reason);
        to.stiffness = stored(from.stiffness);
        to.damping = stored(from.damping);
        to.rest_angle = stored(from.rest_angle);
        to.reflex_gain = stored(from.reflex_gain);
        to.reflex_threshold = stored(from.reflex_threshold);
        to.r2 = from.r2;
        to.catch_angle = from.catch_angle;
        to.samples = static_cast<std::int64_t>(from.samples);
        to.single_speed_band = from.single_speed_band;
        if (from.range) {
            to.range = db::StoredRange{stored(from.range->low), stored(from.range->high),
                                       from.range->end_feel_torque};
        }
    }
    return s;
}

db::StoredImpedance notFittedImpedance(std::int64_t session_id, bool from_assessment,
                                       const std::string& error) {
    db::StoredImpedance s;
    s.session_id = session_id;
    s.from_assessment = from_assessment;
    s.estimator_version = kImpedanceEstimatorVersion;
    for (int j = 0; j < kJoints; ++j) {
        db::StoredJointImpedance& joint = s.joints[static_cast<std::size_t>(j)];
        joint.reason = {db::NotFittedCode::EstimateFailed, j};
        joint.why_not = notFittedText(joint.reason) + ": " + error;
    }
    return s;
}

}  // namespace exo::services
