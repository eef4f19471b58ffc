#include "ui/plot/axis_range.h"

#include <algorithm>
#include <cmath>
#include <span>

namespace exo::ui {

AxisRange niceRange(double lo, double hi, int intervals, double minimumSpan,
                    bool fineSteps) noexcept {
    if (intervals < 1) intervals = 1;
    if (hi < lo) std::swap(lo, hi);
    minimumSpan = std::max(minimumSpan, 1e-12);
    if (hi - lo < minimumSpan) {
        const double mid = (lo + hi) / 2.0;
        lo = mid - minimumSpan / 2.0;
        hi = mid + minimumSpan / 2.0;
    }
    const double raw = (hi - lo) / intervals;
    double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    static constexpr double kCoarse[] = {1.0, 2.0, 2.5, 5.0};
    static constexpr double kFine[] = {1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0};
    const std::span<const double> multiples =
        fineSteps ? std::span<const double>(kFine) : std::span<const double>(kCoarse);
    for (int guard = 0; guard < 8; ++guard, magnitude *= 10.0) {
        for (const double m : multiples) {
            const double step = m * magnitude;
            const double start = std::floor(lo / step + 1e-9) * step;
            if (start + step * intervals >= hi - 1e-9 * step) {
                return AxisRange{start, start + step * intervals, step};
            }
        }
    }
    return AxisRange{lo, hi, (hi - lo) / intervals};
}

int decimalsForStep(double step) noexcept {
    step = std::fabs(step);
    if (!(step > 0.0) || !std::isfinite(step)) return 0;
    for (int d = 0; d < 9; ++d) {
        const double scaled = step * std::pow(10.0, d);
        if (std::fabs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) return d;
    }
    return 9;
}

void AutoRange::reset() noexcept {
    valid_ = false;
    shrinking_ = false;
    range_ = AxisRange{};
}

void AutoRange::fitTo(double dataMin, double dataMax) noexcept {
    const double span = std::max(dataMax - dataMin, settings_.minimumSpan);
    const double pad = span * settings_.headroom;
    double lo = dataMin - pad;
    if (settings_.nonNegative && dataMin >= 0.0) lo = std::max(lo, 0.0);
    range_ = niceRange(lo, dataMax + pad, settings_.intervals, settings_.minimumSpan);
    // A span widened around a small norm can still reach below 0: shift it up.
    if (settings_.nonNegative && dataMin >= 0.0 && range_.lo < 0.0) {
        range_.hi -= range_.lo;
        range_.lo = 0.0;
    }
    valid_ = true;
    shrinking_ = false;
}

const AxisRange& AutoRange::update(double dataMin, double dataMax, double now) noexcept {
    if (!std::isfinite(dataMin) || !std::isfinite(dataMax)) return range_;
    if (dataMax < dataMin) std::swap(dataMin, dataMax);
    if (!valid_ || !range_.contains(dataMin) || !range_.contains(dataMax)) {
        fitTo(dataMin, dataMax);
        return range_;
    }
    // Refitting data narrower than minimumSpan gives the same range again: harmless.
    const bool underused = dataMax - dataMin < settings_.shrinkBelow * range_.span();
    if (!underused) {
        shrinking_ = false;
        return range_;
    }
    if (!shrinking_) {
        shrinking_ = true;
        shrinkSince_ = now;
    } else if (now - shrinkSince_ >= settings_.holdSeconds) {
        fitTo(dataMin, dataMax);
    }
    return range_;
}

}  // namespace exo::ui
