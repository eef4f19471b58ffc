#pragma once
// Which time span a plot shows. Scrolling: the last `seconds` of data, whose end advances
// in whole `stepSeconds` so that the tick labels move once a step, not every frame.
// WholeSession: from the first sample held to a nice end that grows in nice steps.
// Fixed: a static span such as an exercise preview or a stored session: [t0, t1] widened to
// the nearest nice ticks, the tick count free between intervals - 1 and intervals + 2 so
// that little width is lost (0 to 9 s in 6 ticks of 1.5 s); fixedExact keeps [t0, t1].
namespace exo::ui {

enum class TimeMode { Scrolling, WholeSession, Fixed };

struct TimeWindowSettings {
    TimeMode mode = TimeMode::Scrolling;
    double seconds = 10.0;     // Scrolling: the window's length
    double stepSeconds = 1.0;  // Scrolling: the window's end moves in these steps
    double fixedT0 = 0.0;      // Fixed
    double fixedT1 = 10.0;
    bool fixedExact = false;  // Fixed: [t0, t1] exactly, ticks at (t1 - t0) / intervals
    int intervals = 5;        // tick intervals on the time axis
};

struct TimeWindow {
    double t0 = 0.0;
    double t1 = 10.0;
    double tickStep = 2.0;   // (t1 - t0) / intervals
    int intervals = 5;       // tick intervals drawn
    bool inMinutes = false;  // labels in minutes for windows over 3 min
    bool operator==(const TimeWindow&) const = default;
};

// first/last: the data's first and newest times (ignored when hasData is false).
TimeWindow timeWindowFor(const TimeWindowSettings& settings, bool hasData, double first,
                         double last) noexcept;

}  // namespace exo::ui
