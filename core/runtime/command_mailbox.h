#pragma once
// Commands from the application (UI, CLI) to the real-time thread, and the heartbeat
// the command watchdog watches. Lock-free: the application never blocks the loop.
#include <atomic>
#include <cstdint>

#include "core/runtime/spsc_ring.h"

namespace exo {

enum class SessionCommand : std::uint8_t { Pause, Resume, Stop, EmergencyStop };

class CommandMailbox {
  public:
    // Application side (one thread). False when 64 commands are already waiting.
    bool post(SessionCommand command) noexcept { return queue_.push(command); }
    void heartbeat() noexcept { heartbeats_.fetch_add(1, std::memory_order_relaxed); }

    // Real-time side.
    bool take(SessionCommand& command) noexcept { return queue_.pop(command); }
    std::uint64_t heartbeats() const noexcept {
        return heartbeats_.load(std::memory_order_relaxed);
    }

  private:
    SpscRing<SessionCommand> queue_{64};
    std::atomic<std::uint64_t> heartbeats_{0};
};

}  // namespace exo
