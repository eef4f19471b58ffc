#pragma once
// An in-process CAN bus: several endpoints, every frame one endpoint sends is delivered
// to all the others (subject to their filters), in one global order. Deterministic and
// thread-free: an endpoint that has a responder attached (a drive emulator) is served
// synchronously by pump(), which the other endpoints call when they wait for a frame
// and their queue is empty. Errors can be injected: bus-off, dropped or delayed frames.
// Frames are stamped on the network's clock when they are queued. On a ManualClock a
// receive() that finds nothing (after pumping) moves the clock to its deadline: nothing
// arrives by waiting, but the wait takes its time, so SDO timeouts end. Not thread-safe:
// one thread drives the whole network.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hal/can/can_bus.h"
#include "hal/clock/manual_clock.h"

namespace exo::hal {

class VirtualCanNetwork;

// Something that consumes frames from its endpoint when the network pumps it.
class CanResponder {
  public:
    virtual ~CanResponder() = default;
    // Handles at most one received frame; false when there was none.
    virtual bool serviceOneFrame() noexcept = 0;
};

class VirtualCanEndpoint final : public CanBus {
  public:
    static constexpr int kQueueCapacity = 512;

    VirtualCanEndpoint(VirtualCanNetwork& network, int index) : network_(network), index_(index) {}

    CanStatus send(const CanFrame& frame) noexcept override;
    // Polls; when the queue is empty it pumps the responders once, then polls again.
    // The deadline is not waited for (nothing arrives by waiting); a ManualClock is
    // moved to it when nothing came.
    CanStatus receive(CanFrame& frame, double deadline) noexcept override;
    void setFilters(const CanFilter* filters, int count) override;
    const CanBusCounters& counters() const noexcept override { return counters_; }
    const MonotonicClock& clock() const noexcept override;

    int queued() const noexcept { return count_; }

  private:
    friend class VirtualCanNetwork;
    struct Slot {
        CanFrame frame;
        std::uint64_t sequence = 0;
    };
    bool accepts(const CanFrame& frame) const noexcept;
    void enqueue(const CanFrame& frame, std::uint64_t sequence) noexcept;
    bool pop(CanFrame& frame) noexcept;
    std::uint64_t headSequence() const noexcept { return slots_[head_].sequence; }

    VirtualCanNetwork& network_;
    int index_;
    CanResponder* responder_ = nullptr;
    std::array<Slot, kQueueCapacity> slots_{};
    int head_ = 0;
    int count_ = 0;
    std::array<CanFilter, 16> filters_{};
    int filter_count_ = 0;
    CanBusCounters counters_;
};

class VirtualCanNetwork {
  public:
    static constexpr int kMaxDelayed = 32;

    // On CLOCK_MONOTONIC.
    VirtualCanNetwork() = default;
    // On `clock` (it must outlive the network), which receive() moves to its deadlines.
    explicit VirtualCanNetwork(ManualClock& clock) noexcept : clock_(&clock), manual_(&clock) {}
    VirtualCanNetwork(const VirtualCanNetwork&) = delete;
    VirtualCanNetwork& operator=(const VirtualCanNetwork&) = delete;

    // Not real-time. The reference stays valid for the network's lifetime.
    VirtualCanEndpoint& addEndpoint();
    // `responder` serves `endpoint` when the network is pumped.
    void attachResponder(VirtualCanEndpoint& endpoint, CanResponder& responder);

    // Serves every responder, in the global order of the frames they have queued,
    // until all their queues are empty. Re-entrant calls do nothing.
    void pump() noexcept;

    // Injected errors. While bus-off every send() and receive() returns BusOff.
    void setBusOff(bool bus_off) noexcept { bus_off_ = bus_off; }
    bool busOff() const noexcept { return bus_off_; }
    // The next `count` frames with (id & mask) == (match & mask) are lost.
    void dropFrames(std::uint32_t match, std::uint32_t mask, int count) noexcept;
    // The next `count` matching frames arrive after `frames_later` further frames.
    void delayFrames(std::uint32_t match, std::uint32_t mask, int count, int frames_later) noexcept;
    std::uint64_t framesSent() const noexcept { return sequence_; }
    const MonotonicClock& clock() const noexcept { return *clock_; }

  private:
    friend class VirtualCanEndpoint;
    struct FrameRule {
        std::uint32_t match = 0;
        std::uint32_t mask = 0;
        int remaining = 0;
        int frames_later = 0;
        bool matches(const CanFrame& f) const noexcept {
            return remaining > 0 && (f.id & mask) == (match & mask);
        }
    };
    struct DelayedFrame {
        CanFrame frame;
        int sender = -1;
        int frames_left = 0;
    };
    CanStatus transmit(int sender, const CanFrame& frame) noexcept;
    void deliver(int sender, const CanFrame& frame) noexcept;
    void releaseDelayed() noexcept;

    std::vector<std::unique_ptr<VirtualCanEndpoint>> endpoints_;
    const MonotonicClock* clock_ = &systemMonotonicClock();
    ManualClock* manual_ = nullptr;
    bool bus_off_ = false;
    bool pumping_ = false;
    std::uint64_t sequence_ = 0;
    FrameRule drop_;
    FrameRule delay_;
    std::array<DelayedFrame, kMaxDelayed> delayed_{};
};

}  // namespace exo::hal
