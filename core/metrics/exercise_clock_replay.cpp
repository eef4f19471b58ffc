#include "core/metrics/exercise_clock_replay.h"

#include <limits>

#include "core/exercise/quintic_move.h"

namespace exo {
namespace {

bool moving(SessionState s) noexcept {
    return s == SessionState::Running || s == SessionState::Approaching;
}
bool held(SessionState s) noexcept {
    return s == SessionState::Pausing || s == SessionState::Paused;
}
// After these the loop runs no more cycles: tau stays where it was.
bool ended(SessionState s) noexcept {
    return s == SessionState::Completed || s == SessionState::Aborted ||
           s == SessionState::EndedEarly || s == SessionState::Idle || s == SessionState::Preparing;
}

}  // namespace

ExerciseClockReplay::ExerciseClockReplay(const ExerciseClockParams& params) : params_(params) {
    // No planned end: the log's first Stopping sample says where the stop began (a press of
    // Stop or the exercise's end alike), and the clock is stopped there.
    clock_.emplace(still_, std::numeric_limits<double>::infinity(), params.pause_ramp_time, 1.0);
}

void ExerciseClockReplay::command(SessionState from, SessionState to) noexcept {
    if (to == SessionState::Stopping && from != SessionState::Stopping) {
        clock_->stop();
    } else if (to == SessionState::Pausing && !held(from)) {
        clock_->pause();
    } else if (moving(to) && held(from)) {
        clock_->resume();
    }
}

double ExerciseClockReplay::next(const TelemetrySample& s) noexcept {
    if (!started_) {
        // Before the hand-over (the drives enabling, the hold alone) the loop's clock has not
        // started: it reads its initial 0.
        if (ended(s.state)) return clock_->exerciseTime();
        started_ = true;
        // The loop's approach starts at tau = -T, T whole periods, where t = -T too.
        if (s.t < 0.0) clock_->beginWithApproach(QuinticMove(Vec2::Zero(), DesiredState{}, -s.t));
        next_cycle_ = s.cycle;
    }
    // Cycles missing from the log: their steps, at the rate the clock had.
    while (next_cycle_ < s.cycle && !ended(state_)) {
        clock_->next(params_.period);
        ++next_cycle_;
    }
    if (ended(s.state)) {
        state_ = s.state;
        next_cycle_ = s.cycle + 1;
        return clock_->exerciseTime();
    }
    // The command of this cycle came before its step; the sample's state is the one after it.
    command(state_, s.state);
    state_ = s.state;
    const double tau = clock_->exerciseTime();
    clock_->next(params_.period);
    next_cycle_ = s.cycle + 1;
    return tau;
}

}  // namespace exo
