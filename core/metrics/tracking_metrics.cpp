#include "core/metrics/tracking_metrics.h"

#include <algorithm>
#include <cmath>

namespace exo {
namespace {

double share(double model, double robust) {
    const double total = model + robust;
    return total > 0.0 ? model / total : 0.0;
}

}  // namespace

TrackingMetrics::TrackingMetrics(double dt, double delta, Vec2 torque_limits, double settle_time,
                                 double dead_zone_from)
    : dt_(dt),
      delta_(delta),
      torque_limits_(torque_limits),
      settle_time_(settle_time),
      dead_zone_from_(dead_zone_from) {}

void TrackingMetrics::onStep(const StepRecord& r) {
    const Vec2 e = r.desired.q - r.measured.q;
    const bool after = r.t >= settle_time_ - 1e-12;
    squared_error_ += e.cwiseAbs2();
    sum_.max_abs_error = sum_.max_abs_error.cwiseMax(e.cwiseAbs());
    if (after) {
        squared_error_after_ += e.cwiseAbs2();
        sum_.max_abs_error_after_settle = sum_.max_abs_error_after_settle.cwiseMax(e.cwiseAbs());
        sum_.peak_s_norm_after_settle = std::max(sum_.peak_s_norm_after_settle, r.control.s_norm);
        ++steps_after_;
    }
    if (r.t >= dead_zone_from_ - 1e-12) {
        sum_.peak_s_norm_after_dead_zone_start =
            std::max(sum_.peak_s_norm_after_dead_zone_start, r.control.s_norm);
    }
    for (int j = 0; j < kJoints; ++j) {
        if (std::fabs(e[j]) >= kSettleTolerance) sum_.settling_time[j] = r.t;
    }
    sum_.peak_abs_u = sum_.peak_abs_u.cwiseMax(r.u_applied.cwiseAbs());
    if ((r.control.u.cwiseAbs() - torque_limits_).maxCoeff() > 0.0) ++sum_.saturated_steps;
    if (r.control.s_norm >= delta_) sum_.last_time_s_at_or_above_delta = r.t;
    sum_.peak_s_norm = std::max(sum_.peak_s_norm, r.control.s_norm);
    sum_.integral_s_norm += r.control.s_norm * dt_;
    sum_.final_w_norm = r.control.w_norm;
    const double model = r.control.u_model.cwiseAbs().sum();
    const double robust = r.control.u_robust.cwiseAbs().sum();
    if (r.t < 1.0) {
        model_first_ += model;
        robust_first_ += robust;
    }
    if (after) {
        model_after_ += model;
        robust_after_ += robust;
    }
    ++sum_.steps;
}

TrackingSummary TrackingMetrics::summary() const {
    TrackingSummary s = sum_;
    s.duration = static_cast<double>(s.steps) * dt_;
    if (s.steps > 0) s.rms_error = (squared_error_ / static_cast<double>(s.steps)).cwiseSqrt();
    if (steps_after_ > 0) {
        s.rms_error_after_settle =
            (squared_error_after_ / static_cast<double>(steps_after_)).cwiseSqrt();
    }
    s.model_share_first_second = share(model_first_, robust_first_);
    s.model_share_after_settle = share(model_after_, robust_after_);
    return s;
}

}  // namespace exo
