#include "services/session/event_lines.h"

#include <algorithm>
#include <cmath>

#include "core/runtime/session_types.h"

namespace exo::services {
namespace {

bool isStall(const db::StoredEvent& e) {
    return e.code == static_cast<int>(EventCode::ControlStall);
}

bool isStop(const db::StoredEvent& e) {
    return e.code == static_cast<int>(EventCode::StopRequested);
}

// The move into the stop that a stop_requested of the same cycle made.
bool isTheStopsOwnStep(const db::StoredEvent& e, const EventLine& last) {
    return e.code == static_cast<int>(EventCode::StateChanged) &&
           static_cast<SessionState>(std::lround(e.value2)) == SessionState::Stopping &&
           isStop(last.event) && last.event.t == e.t;
}

}  // namespace

bool appendEventLine(std::vector<EventLine>& lines, const db::StoredEvent& e) {
    if (!lines.empty() && isTheStopsOwnStep(e, lines.back())) return true;
    if (isStall(e) && !lines.empty() && isStall(lines.back().event)) {
        EventLine& group = lines.back();
        group.stalls = std::max<std::size_t>(group.stalls, 1) + 1;
        group.last_t = e.t;
        group.last_time = e.time;
        group.longest_s = std::max(group.longest_s, e.value1);
        return true;
    }
    EventLine line;
    line.event = e;
    line.last_t = e.t;
    line.last_time = e.time;
    line.longest_s = isStall(e) ? e.value1 : 0.0;
    if (!lines.empty()) line.after_stop = lines.back().after_stop;
    if (isStop(e) && !line.after_stop) {
        const db::StopCause by = db::stopCauseOf(e.value1);
        line.after_stop = by == db::StopCause::Unknown ? db::StopCause::Therapist : by;
    }
    lines.push_back(line);
    return false;
}

std::vector<EventLine> eventLines(const std::vector<db::StoredEvent>& events) {
    std::vector<EventLine> lines;
    for (const db::StoredEvent& e : events) appendEventLine(lines, e);
    return lines;
}

}  // namespace exo::services
