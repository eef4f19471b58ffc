#pragma once
// Axis ranges for a fixed number of tick intervals: "nice" steps (1, 2, 2.5, 5 times a
// power of ten) and the y auto-range with hysteresis, so that ranges change rarely: it
// grows at once (with headroom) when the data leaves it, and shrinks only when the data
// has used less than 40% of it for holdSeconds of data time (not wall-clock time).
namespace exo::ui {

struct AxisRange {
    double lo = 0.0;
    double hi = 1.0;
    double step = 0.25;  // the tick spacing: (hi - lo) / intervals

    double span() const noexcept { return hi - lo; }
    bool contains(double v) const noexcept { return v >= lo && v <= hi; }
    bool operator==(const AxisRange&) const = default;
};

// The smallest nice step whose `intervals` steps, starting at a multiple of the step,
// cover [lo, hi]. A degenerate [lo, hi] is widened to minimumSpan first. fineSteps adds
// 1.2, 1.5, 3, 4, 6 and 8 (time axes: 60 min in 5 ticks of 12 min, not 100 min).
AxisRange niceRange(double lo, double hi, int intervals, double minimumSpan,
                    bool fineSteps = false) noexcept;

// The decimals a tick label needs to tell the ticks of `step` apart (0 for 5, 1 for 2.5).
int decimalsForStep(double step) noexcept;

class AutoRange {
  public:
    struct Settings {
        int intervals = 4;
        double minimumSpan = 1e-3;  // in the data's unit: the smallest range ever shown
        double headroom = 0.1;      // added on each side when growing, as a share of the span
        double shrinkBelow = 0.4;   // shrink when the data uses less than this share
        double holdSeconds = 3.0;   // ... for at least this long
        bool nonNegative = false;   // data that cannot be negative (a norm): never below 0
    };

    AutoRange() = default;
    explicit AutoRange(Settings settings) : settings_(settings) {}

    // Updates the range for the data [dataMin, dataMax] seen at data time `now` (s).
    const AxisRange& update(double dataMin, double dataMax, double now) noexcept;
    void reset() noexcept;

    const AxisRange& range() const noexcept { return range_; }
    bool hasRange() const noexcept { return valid_; }
    const Settings& settings() const noexcept { return settings_; }

  private:
    void fitTo(double dataMin, double dataMax) noexcept;

    Settings settings_{};
    AxisRange range_{};
    bool valid_ = false;
    bool shrinking_ = false;
    double shrinkSince_ = 0.0;
};

}  // namespace exo::ui
