#pragma once
// How fast the adaptive estimates move once the task stops exciting them: the rate
// (theta_hat(t_end) - theta_hat(t_from)) / (t_end - t_from) of each parameter, per second.
// Seed 001, section IV: after 1.5 s the Slotine-Li payload estimate drifts under
// velocity noise; the Berghuis one does not.
#include <vector>

#include "core/runtime/step_observer.h"

namespace exo {

class ParameterDrift final : public StepObserver {
  public:
    explicit ParameterDrift(double from_time) : from_time_(from_time) {}
    void onStep(const StepRecord& r) override;

    // Per parameter; empty before the run reached from_time or without parameters.
    std::vector<double> ratePerSecond() const;
    // The largest |rate| over the parameters (0 when there are none).
    double maxAbsRate() const;
    double fromTime() const { return from_time_; }

  private:
    double from_time_;
    double start_t_ = -1.0, last_t_ = -1.0;
    std::vector<double> start_, last_;
};

}  // namespace exo
