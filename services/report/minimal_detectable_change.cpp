#include "services/report/minimal_detectable_change.h"

#include <cmath>
#include <numeric>

namespace exo::report {

std::optional<MinimalDetectableChange> minimalDetectableChange(
    const std::vector<std::vector<double>>& by_day) {
    MinimalDetectableChange m;
    double squares = 0.0;
    int degrees = 0;
    for (const std::vector<double>& day : by_day) {
        if (day.size() < 2) continue;
        const double mean =
            std::accumulate(day.begin(), day.end(), 0.0) / static_cast<double>(day.size());
        for (double x : day) squares += (x - mean) * (x - mean);
        degrees += static_cast<int>(day.size()) - 1;
        ++m.days;
        m.measurements += static_cast<int>(day.size());
    }
    if (degrees == 0) return std::nullopt;
    m.sem = std::sqrt(squares / degrees);
    m.mdc95 = 1.96 * std::sqrt(2.0) * m.sem;
    return m;
}

}  // namespace exo::report
