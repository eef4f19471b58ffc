#include "ui/plot/time_window.h"

#include <algorithm>
#include <cmath>

#include "ui/plot/axis_range.h"

namespace exo::ui {

namespace {
constexpr double kMinutesFrom = 180.0;

TimeWindow spanning(double t0, double t1, int intervals) {
    TimeWindow w;
    w.t0 = t0;
    w.t1 = t1;
    w.tickStep = (t1 - t0) / intervals;
    w.intervals = intervals;
    w.inMinutes = t1 - t0 > kMinutesFrom;
    return w;
}
}  // namespace

TimeWindow timeWindowFor(const TimeWindowSettings& settings, bool hasData, double first,
                         double last) noexcept {
    const int intervals = std::max(1, settings.intervals);
    const double length = settings.seconds > 0.0 ? settings.seconds : 10.0;
    switch (settings.mode) {
        case TimeMode::Fixed: {
            const double t1 =
                settings.fixedT1 > settings.fixedT0 ? settings.fixedT1 : settings.fixedT0 + 1.0;
            if (settings.fixedExact) return spanning(settings.fixedT0, t1, intervals);
            const bool minutes = t1 - settings.fixedT0 > kMinutesFrom;
            const double unit = minutes ? 60.0 : 1.0;
            AxisRange best;
            int best_n = 0;
            // The asked-for count first: on a tie it is kept.
            const int counts[] = {intervals, intervals + 1, intervals - 1, intervals + 2};
            for (const int n : counts) {
                if (n < 2) continue;
                const AxisRange r = niceRange(settings.fixedT0 / unit, t1 / unit, n, 1e-6, true);
                if (best_n == 0 || r.span() < best.span() - 1e-9) {
                    best = r;
                    best_n = n;
                }
            }
            TimeWindow w = spanning(best.lo * unit, best.hi * unit, best_n);
            w.inMinutes = minutes;
            return w;
        }
        case TimeMode::WholeSession: {
            if (!hasData) return spanning(0.0, length, intervals);
            // A nice range, in seconds or in minutes: its end moves only in nice steps.
            const bool minutes = last - first > kMinutesFrom;
            const double unit = minutes ? 60.0 : 1.0;
            const double end = std::max(last, first + length);
            const AxisRange r = niceRange(first / unit, end / unit, intervals, 1e-6, true);
            TimeWindow w = spanning(r.lo * unit, r.hi * unit, intervals);
            w.inMinutes = minutes;
            return w;
        }
        case TimeMode::Scrolling:
        default: {
            if (!hasData) return spanning(0.0, length, intervals);
            const double step = settings.stepSeconds > 0.0 ? settings.stepSeconds : 1.0;
            const double end = std::max(std::ceil(last / step - 1e-9) * step,
                                        std::floor(first / step + 1e-9) * step + length);
            return spanning(end - length, end, intervals);
        }
    }
}

}  // namespace exo::ui
