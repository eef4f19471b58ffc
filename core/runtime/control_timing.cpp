#include "core/runtime/control_timing.h"

#include <algorithm>
#include <cmath>

namespace exo {

ControlTimingMonitor::ControlTimingMonitor(const SafetyLimits& limits, double period)
    : limits_(limits),
      window_(static_cast<std::size_t>(std::max(1L, std::lround(1.0 / period))), 0) {}

bool ControlTimingMonitor::onDeadlines(long deadlines, long missed) noexcept {
    const long n = windowLength();
    // A stall longer than the window fills it with misses; only the last n matter.
    const long first_missed = deadlines - std::min(missed, deadlines);
    for (long i = std::max(0L, deadlines - n); i < deadlines; ++i) {
        const std::uint8_t bit = i >= first_missed ? 1 : 0;
        missed_in_window_ += bit - window_[static_cast<std::size_t>(next_)];
        window_[static_cast<std::size_t>(next_)] = bit;
        next_ = (next_ + 1) % n;
        filled_ = std::min(filled_ + 1, n);
    }
    const double share = missedShare();
    if (filled_ == n) figures_.worst_missed_share = std::max(figures_.worst_missed_share, share);
    // Over any 1 s: a window not yet full counts its empty slots as kept.
    return share > limits_.max_missed_share;
}

double ControlTimingMonitor::missedShare() const noexcept {
    return static_cast<double>(missed_in_window_) / static_cast<double>(windowLength());
}

ControlTimingMonitor::Gap ControlTimingMonitor::onGap(double gap_s) noexcept {
    const double ms = gap_s * 1e3;
    std::size_t bin = 0;
    while (bin < kGapBinEdgesMs.size() && ms >= kGapBinEdgesMs[bin]) ++bin;
    ++figures_.gap_histogram[bin];
    figures_.longest_gap_s = std::max(figures_.longest_gap_s, gap_s);
    if (gap_s > limits_.max_control_gap) {
        ++figures_.stalls;
        return ++figures_.long_gaps == 1 ? Gap::Long : Gap::SecondLong;
    }
    if (gap_s > limits_.stall_warning) {
        ++figures_.stalls;
        return Gap::Stall;
    }
    return Gap::Normal;
}

}  // namespace exo
