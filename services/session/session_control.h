#pragma once
// The caller's handle on a session: commands to the real-time loop and the state to
// show. Every member may be called from any thread at any time, before, during or after
// the session; nothing blocks. The emergency stop goes straight into the loop's
// lock-free mailbox: it acts on the next control cycle, whatever the other threads do.
#include <atomic>

#include "core/runtime/command_mailbox.h"
#include "core/runtime/session_types.h"

namespace exo::services {

class SessionControl {
  public:
    bool pause() noexcept { return mailbox_.post(SessionCommand::Pause); }
    bool resume() noexcept { return mailbox_.post(SessionCommand::Resume); }
    bool stop() noexcept { return mailbox_.post(SessionCommand::Stop); }
    bool emergencyStop() noexcept { return mailbox_.post(SessionCommand::EmergencyStop); }
    // The application window's watch (the GUI only): armed before the session starts, then
    // beaten by the GUI thread while it runs; its silence past safety.window_silence ends the
    // session early with the smooth stop. The CLI arms nothing.
    void watchWindow() noexcept { mailbox_.armWindowWatch(); }
    void beat() noexcept { mailbox_.windowBeat(); }

    // The loop's state, refreshed by the service at its drain rate.
    SessionState state() const noexcept { return state_.load(std::memory_order_acquire); }

    // For the service.
    CommandMailbox& mailbox() noexcept { return mailbox_; }
    void publishState(SessionState s) noexcept { state_.store(s, std::memory_order_release); }

  private:
    CommandMailbox mailbox_;
    std::atomic<SessionState> state_{SessionState::Idle};
};

}  // namespace exo::services
