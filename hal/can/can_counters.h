#pragma once
// What the CAN master counted since its last configure(): written on the real-time
// thread, read from any other thread while a session runs (relaxed atomics: each count
// is exact, a snapshot is not one instant across counts). A flaky bus shows here before
// it faults.
#include <atomic>
#include <cstdint>

namespace exo::hal {

// A plain copy of the counts.
struct CanCounters {
    std::uint64_t frames_sent = 0;      // by the real-time cycle: SYNC, RPDOs, safe state
    std::uint64_t frames_received = 0;  // by the real-time cycle, error frames excluded
    std::uint64_t wrong_length = 0;     // frames of a known COB-ID with a wrong length
    std::uint64_t unknown_frames = 0;   // COB-IDs nobody here handles
    std::uint64_t error_frames = 0;     // CAN error frames (SocketCAN CAN_ERR_FLAG)
    std::uint64_t queue_drops = 0;      // frames lost to a full queue (see CanExo)
    std::uint64_t missed_feedback = 0;  // drive-cycles without both TPDOs
    std::uint64_t emcy = 0;             // EMCY frames, error resets included
};

class AtomicCanCounters {
  public:
    using Counter = std::atomic<std::uint64_t>;
    static_assert(Counter::is_always_lock_free, "the real-time thread must not lock");

    static void add(Counter& counter, std::uint64_t n = 1) noexcept {
        counter.fetch_add(n, std::memory_order_relaxed);
    }
    static void set(Counter& counter, std::uint64_t value) noexcept {
        counter.store(value, std::memory_order_relaxed);
    }

    CanCounters snapshot() const noexcept {
        auto get = [](const Counter& c) { return c.load(std::memory_order_relaxed); };
        return {get(frames_sent),  get(frames_received), get(wrong_length),    get(unknown_frames),
                get(error_frames), get(queue_drops),     get(missed_feedback), get(emcy)};
    }
    void reset() noexcept {
        for (Counter* c : {&frames_sent, &frames_received, &wrong_length, &unknown_frames,
                           &error_frames, &queue_drops, &missed_feedback, &emcy}) {
            set(*c, 0);
        }
    }

    Counter frames_sent{0};
    Counter frames_received{0};
    Counter wrong_length{0};
    Counter unknown_frames{0};
    Counter error_frames{0};
    Counter queue_drops{0};
    Counter missed_feedback{0};
    Counter emcy{0};
};

}  // namespace exo::hal
