#include "core/metrics/parameter_drift.h"

#include <algorithm>
#include <cmath>

namespace exo {

void ParameterDrift::onStep(const StepRecord& r) {
    if (r.t < from_time_ - 1e-12) return;
    if (start_t_ < 0.0) {
        start_t_ = r.t;
        start_.assign(r.parameters.begin(), r.parameters.end());
        last_.resize(start_.size());
    }
    last_t_ = r.t;
    std::copy(r.parameters.begin(), r.parameters.begin() + static_cast<long>(last_.size()),
              last_.begin());
}

std::vector<double> ParameterDrift::ratePerSecond() const {
    std::vector<double> rate;
    if (start_t_ < 0.0 || last_t_ <= start_t_) return rate;
    for (std::size_t i = 0; i < start_.size(); ++i) {
        rate.push_back((last_[i] - start_[i]) / (last_t_ - start_t_));
    }
    return rate;
}

double ParameterDrift::maxAbsRate() const {
    double m = 0.0;
    for (double r : ratePerSecond()) m = std::max(m, std::fabs(r));
    return m;
}

}  // namespace exo
