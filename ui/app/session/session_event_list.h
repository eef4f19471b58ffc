#pragma once
// The Session page's events as they arrive, worded for the therapist (EventText), one line
// each, told by the one clock (EventClockText), except that a run of control-loop stall warnings
// stays one line with the count and the longest (the grouping of the reports,
// services::appendEventLine), so a noisy PC does not bury the other events. The state machine's
// internal steps are left out; the samples the live display skipped show as one warning line,
// updated as they grow.
#include <cstdint>
#include <vector>

#include "core/metrics/event_clock.h"
#include "core/runtime/session_types.h"
#include "services/session/event_lines.h"

class QListWidget;
class QListWidgetItem;

namespace exo::ui {

class SessionEventList {
  public:
    explicit SessionEventList(QListWidget* list) : list_(list) {}

    // An event with its exercise clock (EventClockText words the time).
    void add(const TimedEvent& event);
    // The live display's drops so far (services::LiveFeed::droppedSamples()), at exercise
    // time `tau`.
    void setDisplayDrops(std::uint64_t samples, double tau);
    void clear();

  private:
    QListWidget* list_;
    std::vector<services::EventLine> last_;  // the list's last line only
    QListWidgetItem* last_item_ = nullptr;   // last_'s line, when it is shown
    QListWidgetItem* drops_ = nullptr;       // the display's drop warning, once there is one
    std::uint64_t drops_shown_ = 0;
};

}  // namespace exo::ui
