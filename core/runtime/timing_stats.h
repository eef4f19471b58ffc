#pragma once
// Mean, p99 and max of a duration measured once per cycle, in microseconds. A fixed
// histogram (allocated at construction) gives the percentile without sorting or
// allocating on the real-time thread.
#include <cstdint>
#include <vector>

namespace exo {

struct TimingFigures {
    double mean = 0.0;
    double p99 = 0.0;
    double max = 0.0;
    std::uint64_t count = 0;
};

class TimingStats {
  public:
    // Resolution 0.5 us up to `range_us`; longer samples count in the last bin (and max).
    explicit TimingStats(double range_us = 20000.0);

    void add(double microseconds) noexcept;
    TimingFigures figures() const;
    void clear() noexcept;

  private:
    static constexpr double kBinWidthUs = 0.5;
    std::vector<std::uint32_t> bins_;
    double sum_ = 0.0;
    double max_ = 0.0;
    std::uint64_t count_ = 0;
};

}  // namespace exo
