#pragma once
// Figures of one run, accumulated step by step: what the JSON summary reports.
#include "core/math/types.h"
#include "core/runtime/step_observer.h"

namespace exo {

struct TrackingSummary {
    long steps = 0;
    double duration = 0.0;
    Vec2 rms_error = Vec2::Zero();
    Vec2 rms_error_after_settle = Vec2::Zero();  // from settle_time on
    Vec2 max_abs_error = Vec2::Zero();
    Vec2 max_abs_error_after_settle = Vec2::Zero();
    Vec2 peak_abs_u = Vec2::Zero();
    long saturated_steps = 0;
    // Last time ||s|| >= delta; negative when it never was.
    double last_time_s_at_or_above_delta = -1.0;
    double peak_s_norm = 0.0;
    double peak_s_norm_after_settle = 0.0;
    // From dead_zone_from on: whether ||s|| stays in the adaptation dead zone.
    double peak_s_norm_after_dead_zone_start = 0.0;
    double integral_s_norm = 0.0;  // s * rad/s
    double final_w_norm = 0.0;
    // Share of the torque carried by the model part, sum|u_model| / sum(|u_model|+|u_robust|).
    double model_share_first_second = 0.0;
    double model_share_after_settle = 0.0;
    // Last time |e_j| >= 0.01 rad (negative when never): when the transient is over.
    Vec2 settling_time = Vec2::Constant(-1.0);
};

class TrackingMetrics final : public StepObserver {
  public:
    static constexpr double kSettleTolerance = 0.01;  // rad

    // delta: the dead-zone width of ||s||; settle_time: where "after" figures start.
    TrackingMetrics(double dt, double delta, Vec2 torque_limits, double settle_time = 10.0,
                    double dead_zone_from = 8.0);
    void onStep(const StepRecord& r) override;
    TrackingSummary summary() const;

  private:
    double dt_;
    double delta_;
    Vec2 torque_limits_;
    double settle_time_;
    double dead_zone_from_;
    TrackingSummary sum_;
    Vec2 squared_error_ = Vec2::Zero();
    Vec2 squared_error_after_ = Vec2::Zero();
    long steps_after_ = 0;
    double model_first_ = 0.0, robust_first_ = 0.0;
    double model_after_ = 0.0, robust_after_ = 0.0;
};

}  // namespace exo
