#pragma once
// A session's events and its end in the therapist's words, from their codes and
// parameters (never from core's English message, which stays for the CLI): the Session
// page's event list, the History page, the session summary and the PDF report.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <QCoreApplication>
#include <QString>

#include "db/session_repository.h"
#include "db/stop_cause.h"
#include "db/telemetry_log.h"
#include "services/session/event_lines.h"

namespace exo::ui {

class EventText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::EventText)
  public:
    // The event as a sentence; empty for the state machine's internal steps (preparing,
    // the hold reached after a pause, the abort that the safe state already tells), which the
    // lists leave out. `after_stop`: who asked for the smooth stop before it, if one came
    // (services::EventLine::after_stop): the arm at rest then ends a stopped session.
    static QString event(const db::StoredEvent& e,
                         const std::optional<db::StopCause>& after_stop = std::nullopt);
    // One line of services::eventLines: its event, or its run of stall warnings, with the
    // run's first and last times written by `time` (from an event's clock, or its t).
    using TimeText = std::function<QString(const std::optional<EventTime>&, double)>;
    static QString line(const services::EventLine& line, const TimeText& time);
    // What to do about stalls of the control loop, said after each stall warning.
    static QString stallAdvice();
    // Who asked for a smooth stop, as the lists word the stop_requested event.
    static QString stop(db::StopCause by);
    // How a session ended: worded from its code, or its stored text when it has none (a
    // row older than schema 6, an imported rescue). Empty when neither is known.
    static QString endReason(const std::optional<db::EndCause>& cause,
                             const std::optional<std::string>& stored);
    // The samples the live display skipped (services::LiveFeed's drops): the recorder
    // stored them all, so the log is complete.
    static QString displayDrops(std::uint64_t samples);
    // A safety trip (the lists make it stand out); a stall warning is not one.
    static bool isTrip(int code);
    // What kind of event it is, in a word or two, for the report's event table ("Safety
    // trip", "Timing warning", "Therapist"...); the code's name stays in the CSV and JSON.
    static QString kind(int code);
};

}  // namespace exo::ui
