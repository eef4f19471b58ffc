#pragma once
// A session's events as lines to show (the GUI's list, the reports): a run of control-loop
// stall warnings in a row is one line with the count and the longest, so that a noisy PC does
// not bury the other events; the state change a stop makes in the same cycle adds no line of
// its own (the stop's line says it), and every line after a stop knows who asked for it, so
// that "the arm is at rest" can say whether the session completed or was stopped.
#include <cstddef>
#include <optional>
#include <vector>

#include "db/stop_cause.h"
#include "db/telemetry_log.h"

namespace exo::services {

struct EventLine {
    db::StoredEvent event;               // the line's event; for a group, its first stall
    std::size_t stalls = 0;              // 0: one event; else the stalls grouped into this line
    double last_t = 0.0;                 // of the group's last stall
    std::optional<EventTime> last_time;  // its clock (none: told by last_t)
    double longest_s = 0.0;              // the group's longest gap
    // Who asked for the smooth stop before this line, if one came (Therapist for a stop
    // stored before schema 11).
    std::optional<db::StopCause> after_stop;
};

// Two or more stall warnings with no other event between them become one line.
std::vector<EventLine> eventLines(const std::vector<db::StoredEvent>& events);
// The same, one event at a time (the GUI's live list): true when `e` joined the last line
// (a stall into its group, or the stop's own state change), false when it opened a new one.
bool appendEventLine(std::vector<EventLine>& lines, const db::StoredEvent& e);

}  // namespace exo::services
