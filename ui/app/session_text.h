#pragma once
// A stored session's status and times in the therapist's words, for every table that lists
// sessions or weights (History, the Subjects page's history, learned weights).
#include <string>

#include <QCoreApplication>
#include <QString>

#include "db/session_repository.h"

namespace exo::ui {

class SessionText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::SessionText)
  public:
    static QString status(db::SessionStatus status);
    // "2025-03-04 10:12" from the stored UTC ISO time, shown in local time.
    static QString localTime(const std::string& iso_utc);
};

}  // namespace exo::ui
