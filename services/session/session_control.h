#pragma once
// The caller's handle on a session: commands to the real-time loop and the state to
// show. Every member may be called from any thread at any time, before, during or after
// the session; nothing blocks. The emergency stop goes straight into the loop's
// lock-free mailbox: it acts on the next control cycle, whatever the other threads do.
// A smooth stop carries who asked for it (db::StopCause): the first one claimed is the one
// the session's end names, once the loop reports that a stop took effect (its
// stop_requested event); a stop the loop made itself (--inject stop@S) is the therapist's.
#include <atomic>
#include <optional>

#include "core/runtime/command_mailbox.h"
#include "core/runtime/session_types.h"
#include "db/stop_cause.h"

namespace exo::services {

class SessionControl {
  public:
    bool pause() noexcept { return mailbox_.post(SessionCommand::Pause); }
    bool resume() noexcept { return mailbox_.post(SessionCommand::Resume); }
    // `who`: the therapist, or the application itself (a failed recorder, a silent window,
    // Quit), which ends the session ended_early rather than stopped.
    bool stop(db::StopCause who = db::StopCause::Therapist) noexcept {
        claim(who);
        return mailbox_.post(SessionCommand::Stop);
    }
    bool emergencyStop() noexcept { return mailbox_.post(SessionCommand::EmergencyStop); }
    // The application window's watch (the GUI only): armed before the session starts, then
    // beaten by the GUI thread while it runs; its silence past safety.window_silence ends the
    // session early with the smooth stop. The CLI arms nothing.
    void watchWindow() noexcept { mailbox_.armWindowWatch(); }
    void beat() noexcept { mailbox_.windowBeat(); }

    // The loop's state, refreshed by the service at its drain rate.
    SessionState state() const noexcept { return state_.load(std::memory_order_acquire); }
    // The exercise's planned length, s (an assessment's shrinks as its stretches meet the
    // patient's end-feel); 0 until the service has published it.
    double plannedDuration() const noexcept { return planned_.load(std::memory_order_acquire); }

    // For the service.
    CommandMailbox& mailbox() noexcept { return mailbox_; }
    void publishState(SessionState s) noexcept { state_.store(s, std::memory_order_release); }
    void publishPlannedDuration(double s) noexcept { planned_.store(s, std::memory_order_release); }
    // The loop's stop_requested has come: the stop that took effect, and who asked for it.
    db::StopCause stopTookEffect() noexcept {
        claim(db::StopCause::Therapist);  // nobody claimed it: the loop's own injected Stop
        const db::StopCause who = claimed_.load(std::memory_order_acquire);
        effective_.store(who, std::memory_order_release);
        return who;
    }
    // Who asked for the stop that took effect; none when no smooth stop took effect.
    std::optional<db::StopCause> effectiveStop() const noexcept {
        const db::StopCause who = effective_.load(std::memory_order_acquire);
        if (who == db::StopCause::Unknown) return std::nullopt;
        return who;
    }

  private:
    void claim(db::StopCause who) noexcept {
        db::StopCause none = db::StopCause::Unknown;
        claimed_.compare_exchange_strong(none, who, std::memory_order_acq_rel);
    }

    CommandMailbox mailbox_;
    std::atomic<SessionState> state_{SessionState::Idle};
    std::atomic<double> planned_{0.0};
    std::atomic<db::StopCause> claimed_{db::StopCause::Unknown};
    std::atomic<db::StopCause> effective_{db::StopCause::Unknown};
};

// Writes who asked into the loop's stop_requested (its value1, db/stop_cause.h) as the event
// passes on the session's consumer thread, and records that the stop took effect.
inline void annotateStop(SessionEvent& e, SessionControl& control) noexcept {
    if (e.code != EventCode::StopRequested) return;
    e.values[0] = static_cast<double>(control.stopTookEffect());
}

}  // namespace exo::services
