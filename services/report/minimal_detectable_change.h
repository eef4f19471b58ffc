#pragma once
// The minimal detectable change of a measure from repeated measurements on the same day
// (test-retest): the smallest change between two measurements that is larger than their
// error with 95 % confidence.
//
//   SEM   = the within-day standard deviation, pooled over the days with k_d >= 2 repeats:
//           sqrt( sum_d sum_i (x_di - mean_d)^2 / sum_d (k_d - 1) ).
//           For one day of k repeats it is their sample standard deviation (k - 1 in the
//           denominator). Days with a single measurement say nothing about the error and are
//           left out.
//   MDC95 = 1.96 * sqrt(2) * SEM (sqrt(2): both measurements of a change carry the error).
#include <optional>
#include <vector>

namespace exo::report {

struct MinimalDetectableChange {
    double sem = 0.0;
    double mdc95 = 0.0;
    int days = 0;          // days with at least two repeats
    int measurements = 0;  // on those days
};

// `by_day`: each day's repeated values. None when no day has two of them.
std::optional<MinimalDetectableChange> minimalDetectableChange(
    const std::vector<std::vector<double>>& by_day);

}  // namespace exo::report
