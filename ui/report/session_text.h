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
    // "2025-03-04 10:12" (or "10:12:05" with seconds) from the stored UTC ISO time, shown in
    // local time; a text that is not such a time is shown as it is.
    static QString localTime(const std::string& iso_utc, bool seconds = false);
};

}  // namespace exo::ui
