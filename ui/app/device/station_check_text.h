#pragma once
// The station check and the real-time set-up in the user's words: each finding of
// services/station (a code with its figures), whether real-time scheduling is in effect and,
// if not, what to do (core/runtime/realtime_grant.h's advice, as data).
#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include "core/runtime/realtime_grant.h"
#include "services/station/station_findings.h"

namespace exo::ui {

class StationCheckText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::StationCheckText)
  public:
    static QString finding(const services::Finding& finding);
    static QStringList findings(const std::vector<services::Finding>& findings);
    // "Real-time scheduling is in effect (priority up to 99)." or what to do.
    static QString realtime(const RealtimeGrant& grant);
    static QString advice(const RealtimeGrant& grant);
};

}  // namespace exo::ui
