#pragma once
// Reads recorded measurements for `replay`: a CSV with a header holding at least the
// columns t, q_1, q_2, dq_1, dq_2 (any order, other columns ignored), one row per
// control period.
#include <string>
#include <vector>

#include "core/math/types.h"

namespace exo {

struct MeasuredRow {
    double t = 0.0;
    Vec2 q = Vec2::Zero();
    Vec2 dq = Vec2::Zero();
    // The arm's hold in that step's command (columns u_hold_1, u_hold_2 when the file has them;
    // 0 otherwise).
    Vec2 u_hold = Vec2::Zero();
};

// Throws std::runtime_error naming the file, the line and the column on bad input,
// and when consecutive rows are not one control period `dt` apart.
std::vector<MeasuredRow> readMeasurementCsv(const std::string& path, double dt);

}  // namespace exo
