#pragma once
// Schema 11: honest records. The status 'stopped' (the therapist's Stop before the planned
// end), the exercise time delivered against the time planned on each session, and each
// event's exercise clock (tau, and the phase with its elapsed time where tau stands still:
// core/metrics/event_clock.h).
#include "db/connection.h"

namespace exo::db {

void addStoppedStatusAndEventClock(Connection& c);

}  // namespace exo::db
