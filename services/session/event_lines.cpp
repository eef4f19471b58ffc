#include "services/session/event_lines.h"

#include <algorithm>

#include "core/runtime/session_types.h"

namespace exo::services {
namespace {

bool isStall(const db::StoredEvent& e) {
    return e.code == static_cast<int>(EventCode::ControlStall);
}

}  // namespace

bool appendEventLine(std::vector<EventLine>& lines, const db::StoredEvent& e) {
    if (isStall(e) && !lines.empty() && isStall(lines.back().event)) {
        EventLine& group = lines.back();
        group.stalls = std::max<std::size_t>(group.stalls, 1) + 1;
        group.last_t = e.t;
        group.longest_s = std::max(group.longest_s, e.value1);
        return true;
    }
    EventLine line;
    line.event = e;
    line.last_t = e.t;
    line.longest_s = isStall(e) ? e.value1 : 0.0;
    lines.push_back(line);
    return false;
}

std::vector<EventLine> eventLines(const std::vector<db::StoredEvent>& events) {
    std::vector<EventLine> lines;
    for (const db::StoredEvent& e : events) appendEventLine(lines, e);
    return lines;
}

}  // namespace exo::services
