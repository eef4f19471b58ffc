#include "core/runtime/timing_stats.h"

#include <algorithm>
#include <cmath>

namespace exo {

TimingStats::TimingStats(double range_us)
    : bins_(static_cast<std::size_t>(std::ceil(range_us / kBinWidthUs)) + 1, 0u) {}

void TimingStats::add(double microseconds) noexcept {
    const double v = std::max(0.0, microseconds);
    const auto bin = std::min(static_cast<std::size_t>(v / kBinWidthUs), bins_.size() - 1);
    ++bins_[bin];
    sum_ += v;
    max_ = std::max(max_, v);
    ++count_;
}

TimingFigures TimingStats::figures() const {
    TimingFigures f;
    f.count = count_;
    if (count_ == 0) return f;
    f.mean = sum_ / static_cast<double>(count_);
    f.max = max_;
    const auto target = static_cast<std::uint64_t>(std::ceil(0.99 * static_cast<double>(count_)));
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < bins_.size(); ++i) {
        seen += bins_[i];
        if (seen >= target) {
            // Upper edge of the bin, never above the true maximum.
            f.p99 = std::min(static_cast<double>(i + 1) * kBinWidthUs, max_);
            break;
        }
    }
    return f;
}

void TimingStats::clear() noexcept {
    std::fill(bins_.begin(), bins_.end(), 0u);
    sum_ = 0.0;
    max_ = 0.0;
    count_ = 0;
}

}  // namespace exo
