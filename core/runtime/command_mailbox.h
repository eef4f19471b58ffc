#pragma once
// Commands from the application (UI, CLI, the session service) to the real-time thread,
// and the heartbeat the command watchdog watches. Lock-free and multi-producer: the
// GUI thread posts an emergency stop directly while the service's thread posts its own
// (a smooth stop when recording fails); neither ever blocks the loop.
// The two stops are latched flags, not queued messages: a full queue cannot drop them, and
// the loop reads the emergency stop before it enables the drives and first in every cycle.
// Pause and resume are queued (64 at most; post() says when one was refused).
#include <atomic>
#include <cstdint>

#include <boost/lockfree/queue.hpp>

namespace exo {

enum class SessionCommand : std::uint8_t { Pause, Resume, Stop, EmergencyStop };

class CommandMailbox {
  public:
    // Any application thread. The stops always succeed; a pause or resume is refused (false)
    // when 64 commands are already waiting.
    bool post(SessionCommand command) noexcept {
        switch (command) {
            case SessionCommand::EmergencyStop:
                emergency_stop_.store(true, std::memory_order_release);
                return true;
            case SessionCommand::Stop:
                stop_.store(true, std::memory_order_release);
                return true;
            default:
                return queue_.bounded_push(command);
        }
    }
    void heartbeat() noexcept { heartbeats_.fetch_add(1, std::memory_order_relaxed); }

    // Real-time side (one consumer). The emergency stop stays latched once set.
    bool emergencyStopRequested() const noexcept {
        return emergency_stop_.load(std::memory_order_acquire);
    }
    // True once per Stop (the flag is cleared as it is taken).
    bool takeStop() noexcept { return stop_.exchange(false, std::memory_order_acq_rel); }
    bool take(SessionCommand& command) noexcept { return queue_.pop(command); }
    std::uint64_t heartbeats() const noexcept {
        return heartbeats_.load(std::memory_order_relaxed);
    }

  private:
    // Fixed capacity: storage inside the object, nothing allocated after construction.
    boost::lockfree::queue<SessionCommand, boost::lockfree::capacity<64>> queue_;
    std::atomic<bool> emergency_stop_{false};
    std::atomic<bool> stop_{false};
    std::atomic<std::uint64_t> heartbeats_{0};
};

}  // namespace exo
