#pragma once
// The GUI's own copy of a running session: a SessionListener whose callbacks (on the
// session's supervising thread) push into two fixed-capacity lock-free SPSC rings, dropping
// and counting when full, never blocking; the GUI thread drains them on its timer. It adds
// nothing to the real-time thread: the session's feed calls it after its own ring, before
// the recorder stores the sample.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>

#include "core/runtime/spsc_ring.h"
#include "services/session/session_listener.h"

namespace exo::services {

class LiveFeed final : public SessionListener {
  public:
    // Room for ~16 s of 1 kHz samples between two drains: a GUI frame late by seconds
    // still loses nothing.
    static constexpr std::size_t kDefaultSampleCapacity = 16384;
    static constexpr std::size_t kDefaultEventCapacity = 1024;

    explicit LiveFeed(std::size_t sample_capacity = kDefaultSampleCapacity,
                      std::size_t event_capacity = kDefaultEventCapacity);

    // Producer side (the session's consumer thread): wait-free. The events come with their
    // exercise clock (onTimedEvent), a sample after they happened at most.
    void onSample(const TelemetrySample& sample) override;
    void onEvent(const SessionEvent& /*event*/) override {}
    void onTimedEvent(const TimedEvent& event) override;

    // Consumer side (the GUI thread): everything pushed so far, events first, then the
    // samples in order. Returns how many samples were drained.
    std::size_t drain(const std::function<void(const TimedEvent&)>& on_event,
                      const std::function<void(const TelemetrySample&)>& on_sample);

    void onSessionOpened(std::int64_t session_id) override {
        session_id_.store(session_id, std::memory_order_release);
    }
    // The recorded session's id once its row exists; 0 before.
    std::int64_t sessionId() const noexcept { return session_id_.load(std::memory_order_acquire); }

    std::uint64_t droppedSamples() const noexcept { return samples_.dropped(); }
    std::uint64_t droppedEvents() const noexcept { return events_.dropped(); }

  private:
    TelemetryRing samples_;
    SpscRing<TimedEvent> events_;
    std::atomic<std::int64_t> session_id_{0};
};

}  // namespace exo::services
