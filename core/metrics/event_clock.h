#pragma once
// The one clock a session's events are told by, wherever they are shown (the state bar, the
// event lists, the audit trail, the reports, the JSON): the exercise's own clock tau at the
// event, which a pause holds and the approach counts up to 0. Where tau stands still (the
// approach is not yet the exercise, a pause holds it, the return to rest comes after it) an
// event is told by that phase and the time since the phase began instead, so that "Resumed"
// reads "paused for 5.2 s" rather than the same tau as "Paused".
// The session time t stays what joins the events with the log; tau comes from the sample of
// the event's own cycle (TelemetrySample::exercise_time), so an event waits in the clock until
// that sample has been seen (those of the start, before the first cycle, take the first
// sample's). Fed on one consumer thread, in the order it pops them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/runtime/session_types.h"

namespace exo {

// Stored as integers (db::session_event.phase): never renumber.
enum class ClockPhase : std::uint8_t {
    Exercise = 0,  // told by tau
    Approach = 1,  // moving to the start position (tau < 0)
    Hold = 2,      // a pause: from the therapist's Pause (the slowing included) to the Resume
    Return = 3,    // the stop and the return to rest
};
inline constexpr int kLastClockPhase = static_cast<int>(ClockPhase::Return);

const char* toString(ClockPhase phase) noexcept;  // exercise, approach, hold, return

struct EventTime {
    double tau = 0.0;  // s, the exercise's clock at the event
    ClockPhase phase = ClockPhase::Exercise;
    double phase_elapsed = 0.0;  // s since the phase began (0 in the exercise)
};

struct TimedEvent {
    SessionEvent event;
    EventTime time;
};

class EventClock {
  public:
    void onEvent(const SessionEvent& event);
    void onSample(const TelemetrySample& sample);
    // The session has ended: what still waits is timed by the last sample seen (by its own t
    // when there was none: a session that never ran).
    void flush();

    // The events timed so far, in order, handed over once each.
    std::vector<TimedEvent> take();
    bool waiting() const noexcept { return !pending_.empty(); }

  private:
    void time(const SessionEvent& e, double tau);
    // tau of the recent sample at `t`, or the last one's (its own sample is long gone).
    double recentTau(double t) const noexcept;

    // The last samples' (t, tau): an event popped after its cycle's sample finds it here.
    static constexpr std::size_t kRecent = 256;
    struct Recent {
        double t = 0.0, tau = 0.0;
    };
    std::array<Recent, kRecent> recent_{};
    std::size_t recent_count_ = 0;
    std::vector<SessionEvent> pending_;
    std::vector<TimedEvent> ready_;
    bool have_sample_ = false;
    double last_t_ = 0.0;
    double last_tau_ = 0.0;
    SessionState state_ = SessionState::Idle;
    ClockPhase last_phase_ = ClockPhase::Approach;  // what an abort keeps
    double approach_start_ = 0.0, hold_start_ = 0.0, return_start_ = 0.0;
    bool approach_started_ = false;
};

}  // namespace exo
