#include "ui/app/session/session_clock.h"

#include <algorithm>

namespace exo::ui {

void SessionClock::reset(double total_s) {
    *this = SessionClock();
    total_ = total_s;
}

void SessionClock::add(const TelemetrySample& s) {
    // Times on the approach are negative: no sentinel value, the first sample has none.
    const double dt = last_t_ ? s.t - *last_t_ : 0.0;
    last_t_ = s.t;
    const bool stopping = s.state == SessionState::Stopping || s.state == SessionState::Completed ||
                          s.state == SessionState::EndedEarly || s.state == SessionState::Aborted;
    if (!ended_) {
        // tau is negative on the approach and never goes back; the first sample of the stop
        // still holds the tau at which it came (the slowing after it is not exercise given).
        exercise_ = std::clamp(s.exercise_time, exercise_, std::max(exercise_, total_));
        ended_ = stopping;
    }
    const bool paused = s.state == SessionState::Pausing || s.state == SessionState::Paused;
    pause_ = paused ? pause_ + dt : 0.0;
    // A pause on the approach keeps it the approach's time (the pause is shown meanwhile).
    if (s.state == SessionState::Approaching || s.state == SessionState::Running ||
        s.state == SessionState::Stopping)
        approaching_ = s.state == SessionState::Approaching;
    if (s.state == SessionState::Stopping)
        rest_ += dt;
    else if (s.state == SessionState::Approaching)
        approach_ += dt;
}

}  // namespace exo::ui
