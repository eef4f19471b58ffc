#pragma once
// Timing faults judged in time, not in cycles. The control gap is the wall time between
// two torque commands written to the hardware: one stall of the machine is one gap,
// however many deadlines it skipped. The monitor grades each gap (a warning, the smooth
// stop, the safe state for a second long gap) and watches the share of deadlines missed
// in a sliding 1 s window (a sustained loss of rate is the safe state). Real-time safe:
// the window is allocated once, in the constructor.
#include <array>
#include <cstdint>
#include <vector>

#include "core/runtime/session_params.h"

namespace exo {

// Upper bounds (ms) of the gap histogram's bins; the last bin is everything from 50 ms.
inline constexpr std::array<double, 6> kGapBinEdgesMs{1.0, 2.0, 5.0, 10.0, 20.0, 50.0};

struct ControlTimingFigures {
    std::uint64_t stalls = 0;     // gaps over stall_warning (long gaps included)
    std::uint64_t long_gaps = 0;  // gaps over max_control_gap
    double longest_gap_s = 0.0;
    // Gaps by length: below 1 ms, 1-2, 2-5, 5-10, 10-20, 20-50, 50 ms and above.
    std::array<std::uint64_t, kGapBinEdgesMs.size() + 1> gap_histogram{};
    double worst_missed_share = 0.0;  // the largest share missed in any full 1 s window
};

class ControlTimingMonitor {
  public:
    enum class Gap : std::uint8_t { Normal, Stall, Long, SecondLong };

    ControlTimingMonitor(const SafetyLimits& limits, double period);

    // Each wake-up: `deadlines` consumed (1 + skipped), `missed` of them late or skipped.
    // True when more than max_missed_share of the last second's deadlines were missed.
    bool onDeadlines(long deadlines, long missed) noexcept;
    // Each torque command written, with the gap since the previous one.
    Gap onGap(double gap_s) noexcept;

    double missedShare() const noexcept;
    long windowLength() const noexcept { return static_cast<long>(window_.size()); }
    const ControlTimingFigures& figures() const noexcept { return figures_; }

  private:
    SafetyLimits limits_;
    std::vector<std::uint8_t> window_;  // 1 per deadline of the last second: missed
    long next_ = 0;
    long filled_ = 0;
    long missed_in_window_ = 0;
    ControlTimingFigures figures_;
};

}  // namespace exo
