#pragma once
// The time of a session's event as every list shows it (the Session page's events, History,
// the PDF's event table, the state bar's second line), from the one clock of
// core/metrics/event_clock.h: the exercise's clock tau as mm:ss.t, or where tau stands still
// the phase and its own elapsed time ("pause 00:05.2"); an event stored before schema 11 by
// its session time t.
#include <optional>

#include <QCoreApplication>
#include <QString>

#include "core/metrics/event_clock.h"

namespace exo::ui {

class EventClockText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::EventClockText)
  public:
    // mm:ss.t (tenths cut, not rounded: the bar's mm:ss agrees), with a minus below 0.
    static QString clock(double seconds);
    static QString at(const std::optional<EventTime>& time, double t);
    // The phase's word before its elapsed time: "approach", "pause", "return"; empty for the
    // exercise.
    static QString phase(ClockPhase phase);
};

}  // namespace exo::ui
