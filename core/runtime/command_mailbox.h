#pragma once
// Commands from the application (UI, CLI, the session service) to the real-time thread,
// and the heartbeat the command watchdog watches. Lock-free and multi-producer: the
// GUI thread posts an emergency stop directly while the service's thread posts its own
// (a smooth stop when recording fails); neither ever blocks the loop.
#include <atomic>
#include <cstdint>

#include <boost/lockfree/queue.hpp>

namespace exo {

enum class SessionCommand : std::uint8_t { Pause, Resume, Stop, EmergencyStop };

class CommandMailbox {
  public:
    // Any application thread. False when 64 commands are already waiting.
    bool post(SessionCommand command) noexcept { return queue_.bounded_push(command); }
    void heartbeat() noexcept { heartbeats_.fetch_add(1, std::memory_order_relaxed); }

    // Real-time side (one consumer).
    bool take(SessionCommand& command) noexcept { return queue_.pop(command); }
    std::uint64_t heartbeats() const noexcept {
        return heartbeats_.load(std::memory_order_relaxed);
    }

  private:
    // Fixed capacity: storage inside the object, nothing allocated after construction.
    boost::lockfree::queue<SessionCommand, boost::lockfree::capacity<64>> queue_;
    std::atomic<std::uint64_t> heartbeats_{0};
};

}  // namespace exo
