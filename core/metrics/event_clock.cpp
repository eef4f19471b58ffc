#include "core/metrics/event_clock.h"

#include <algorithm>
#include <cmath>

namespace exo {
namespace {

bool holding(SessionState s) noexcept {
    return s == SessionState::Pausing || s == SessionState::Paused;
}

bool returning(SessionState s) noexcept {
    return s == SessionState::Stopping || s == SessionState::Completed ||
           s == SessionState::EndedEarly;
}

}  // namespace

const char* toString(ClockPhase phase) noexcept {
    switch (phase) {
        case ClockPhase::Exercise:
            return "exercise";
        case ClockPhase::Approach:
            return "approach";
        case ClockPhase::Hold:
            return "hold";
        case ClockPhase::Return:
            return "return";
    }
    return "exercise";
}

void EventClock::onEvent(const SessionEvent& e) {
    // In order: once one waits, the later ones wait behind it.
    if (pending_.empty() && have_sample_ && e.t <= last_t_) {
        time(e, recentTau(e.t));
        return;
    }
    pending_.push_back(e);
}

void EventClock::onSample(const TelemetrySample& s) {
    // What came before the first cycle (the start: idle -> preparing -> approaching, stamped
    // t = 0 before the approach's t was known) is told by the first sample.
    const bool first = !have_sample_;
    have_sample_ = true;
    last_t_ = s.t;
    last_tau_ = s.exercise_time;
    recent_[recent_count_++ % kRecent] = {s.t, s.exercise_time};
    std::size_t done = 0;
    while (done < pending_.size() && (first || pending_[done].t <= s.t)) {
        // Its own cycle's sample, or the first one after it when that one was not seen.
        time(pending_[done], s.exercise_time);
        ++done;
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(done));
}

void EventClock::flush() {
    for (const SessionEvent& e : pending_) time(e, have_sample_ ? last_tau_ : e.t);
    pending_.clear();
}

std::vector<TimedEvent> EventClock::take() {
    std::vector<TimedEvent> out;
    out.swap(ready_);
    return out;
}

double EventClock::recentTau(double t) const noexcept {
    const std::size_t n = recent_count_ < kRecent ? recent_count_ : kRecent;
    for (std::size_t k = 0; k < n; ++k) {
        const Recent& r = recent_[(recent_count_ - 1 - k) % kRecent];
        if (r.t <= t) return r.tau;  // the newest at or before t
    }
    return last_tau_;
}

void EventClock::time(const SessionEvent& e, double tau) {
    EventTime when;
    when.tau = tau;
    const SessionState before = state_;
    if (holding(before)) {
        when.phase = ClockPhase::Hold;
        when.phase_elapsed = e.t - hold_start_;
    } else if (returning(before)) {
        when.phase = ClockPhase::Return;
        when.phase_elapsed = e.t - return_start_;
    } else if (before == SessionState::Aborted) {
        when.phase = last_phase_;
        const double start = last_phase_ == ClockPhase::Hold     ? hold_start_
                             : last_phase_ == ClockPhase::Return ? return_start_
                                                                 : approach_start_;
        if (last_phase_ != ClockPhase::Exercise) when.phase_elapsed = e.t - start;
    } else if (before != SessionState::Running && tau < 0.0) {
        when.phase = ClockPhase::Approach;
        when.phase_elapsed = approach_started_ ? e.t - approach_start_ : 0.0;
    }
    when.phase_elapsed = std::max(0.0, when.phase_elapsed);
    if (e.code == EventCode::StateChanged) {
        const auto from = static_cast<SessionState>(std::lround(e.values[0]));
        const auto to = static_cast<SessionState>(std::lround(e.values[1]));
        if (to == SessionState::Approaching && !approach_started_) {
            approach_start_ = e.t;
            approach_started_ = true;
        }
        if (holding(to) && !holding(from)) hold_start_ = e.t;
        if (to == SessionState::Stopping && from != SessionState::Stopping) return_start_ = e.t;
        if (to != SessionState::Aborted) last_phase_ = when.phase;
        state_ = to;
    }
    ready_.push_back({e, when});
}

}  // namespace exo
