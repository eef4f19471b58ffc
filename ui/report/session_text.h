#pragma once
// A stored session's status and times in the therapist's words, for every table that lists
// sessions or weights: the History and Subjects pages, the learned weights, the reports.
#include <cstdint>
#include <optional>
#include <string>

#include <QCoreApplication>
#include <QString>

#include "db/session_repository.h"

namespace exo::ui {

class SessionText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::SessionText)
  public:
    static QString status(db::SessionStatus status);
    // "38367 samples over 38.4 s": a stored log's extent, as History and the PDF both say it
    // (every sample, the approach and the return to rest included).
    static QString recorded(std::int64_t samples, double span_s);
    // "00:21 of 00:40": the exercise delivered against planned; "—" before schema 11.
    static QString exerciseTime(const std::optional<db::ExerciseTime>& exercise);
    // mm:ss, whole seconds cut (as the state bar's clock).
    static QString minutes(double seconds);
    // The stored UTC ISO time in local time, in the locale's short date and time format
    // ("12/17/26 11:28 AM", "17/12/2026 11:28"; with the seconds when asked); a text that
    // is not such a time is shown as it is.
    static QString localTime(const std::string& iso_utc, bool seconds = false);
    // The same for a sentence: "17 Dec 2026, 11:28" (the month's name in the locale's
    // language).
    static QString localTimeInWords(const std::string& iso_utc);
    // A stored backend ("sim", "can:can0") as the Session page's picker names it (its words,
    // translated there); an unknown one as stored. Controllers: ControllerText::name.
    static QString backend(const std::string& name);
};

}  // namespace exo::ui
