#pragma once
// A stored session's status and times in the therapist's words, for every table that lists
// sessions or weights: the History and Subjects pages, the learned weights, the reports.
#include <string>

#include <QCoreApplication>
#include <QString>

#include "db/session_repository.h"

namespace exo::ui {

class SessionText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::SessionText)
  public:
    static QString status(db::SessionStatus status);
    // The stored UTC ISO time in local time, in the locale's short date and time format
    // ("12/17/26 11:28 AM", "17/12/2026 11:28"; with the seconds when asked); a text that
    // is not such a time is shown as it is.
    static QString localTime(const std::string& iso_utc, bool seconds = false);
    // The same for a sentence: "17 Dec 2026, 11:28" (the month's name in the locale's
    // language).
    static QString localTimeInWords(const std::string& iso_utc);
};

}  // namespace exo::ui
