#pragma once
// The Session page's events as they arrive, one line each, except that a run of
// control-loop stall warnings stays one line with the count and the longest (the grouping
// of the reports, services::appendEventLine), so a noisy PC does not bury the other events.
#include <vector>

#include <QCoreApplication>

#include "core/runtime/session_types.h"
#include "services/session/event_lines.h"

class QListWidget;

namespace exo::ui {

class SessionEventList {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::SessionEventList)
  public:
    explicit SessionEventList(QListWidget* list) : list_(list) {}

    void add(const SessionEvent& event);
    void clear();

  private:
    QListWidget* list_;
    std::vector<services::EventLine> last_;  // the list's last line only
};

}  // namespace exo::ui
