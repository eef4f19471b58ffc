#pragma once
// A series reduced to one pixel column: the first, lowest, highest and last value of the
// samples that fall into the column. first/last keep the line between columns where the
// signal really went; min/max keep a one-sample spike visible.
#include <algorithm>
#include <limits>

namespace exo::ui {

struct ColumnStats {
    double first = 0.0;
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
    double last = 0.0;
    int count = 0;  // samples (or buckets) merged into the column; 0 means no data

    bool empty() const noexcept { return count == 0; }

    void add(double v) noexcept { add(v, v, v, v); }
    void add(double f, double lo, double hi, double l) noexcept {
        if (count == 0) first = f;
        min = std::min(min, lo);
        max = std::max(max, hi);
        last = l;
        ++count;
    }
};

}  // namespace exo::ui
