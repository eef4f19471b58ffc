#pragma once
// An in-process CAN bus: several endpoints, every frame one endpoint sends is delivered
// to all the others (subject to their filters). Thread-free and deterministic: an
// endpoint with a responder attached (a drive emulator) is served synchronously, from
// the other endpoints' receive(). Errors can be injected: bus-off, dropped or delayed
// frames. Not thread-safe: one thread drives the whole network.
//
// Timed (on a ManualClock with a bitrate, the default 1 Mbit/s): the network is a
// discrete-event simulation on that clock. A sent frame waits for the wire, from its
// send time on; the wire carries one frame at a time, the lowest identifier of those
// waiting winning arbitration, for its length in bits with its actual bit stuffing
// (can_bit_timing.h); the frame is receivable, and stamped, at its last bit. Responders
// handle each frame at its arrival time and may ask for timed work (their own timers:
// a drive's TPDOs after its processing time, its heartbeat). A receive() with a deadline
// runs the simulation until a frame for it arrives (the clock is then at the frame's
// arrival) or the deadline passes (the clock is then at the deadline): nothing arrives
// by waiting, but the wait takes its time. A poll (deadline in the past) brings the
// simulation up to the clock's now. A clock moved ahead by hand (a stalled loop) is
// caught up in time order at the next receive: what the drives did meanwhile happens
// at its own times.
//
// Untimed (CLOCK_MONOTONIC, or bitrate 0): a frame is delivered to the other endpoints
// when it is sent, stamped with the clock's now; responders are served by pump(), which
// a receiving endpoint with an empty queue calls; a ManualClock moves to a receive's
// deadline when nothing came.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hal/can/can_bit_timing.h"
#include "hal/can/can_bus.h"
#include "hal/can/virtual_can_wire.h"
#include "hal/clock/manual_clock.h"

namespace exo::hal {

class VirtualCanNetwork;

// Something that consumes frames from its endpoint when the network pumps it.
class CanResponder {
  public:
    virtual ~CanResponder() = default;
    // Handles at most one received frame; false when there was none.
    virtual bool serviceOneFrame() noexcept = 0;
    // Timed networks: when the responder next has work of its own (kNever: none), and
    // that work, called at that time (the network's event time; the clock may be ahead).
    // onTimer(t) must move nextTimerTime() past t.
    virtual double nextTimerTime() const noexcept { return kNever; }
    virtual void onTimer(double /*time*/) noexcept {}
};

// Told of every frame an endpoint sends, before the network takes it (may move the
// network's ManualClock: the frame is then sent at the new time).
class CanTransmitObserver {
  public:
    virtual ~CanTransmitObserver() = default;
    virtual void onTransmit(int endpoint, const CanFrame& frame) noexcept = 0;
};

class VirtualCanEndpoint final : public CanBus {
  public:
    static constexpr int kQueueCapacity = 512;

    VirtualCanEndpoint(VirtualCanNetwork& network, int index) : network_(network), index_(index) {}

    CanStatus send(const CanFrame& frame) noexcept override;
    // See the network: timed, runs the bus until a frame arrives or the deadline;
    // untimed, polls, pumping the responders when the queue is empty.
    CanStatus receive(CanFrame& frame, double deadline) noexcept override;
    void setFilters(const CanFilter* filters, int count) override;
    const CanBusCounters& counters() const noexcept override { return counters_; }
    const MonotonicClock& clock() const noexcept override;

    int queued() const noexcept { return count_; }
    int index() const noexcept { return index_; }
    // The network's time of the frame being handled (a responder's), else the clock's.
    double now() const noexcept;

  private:
    friend class VirtualCanNetwork;
    struct Slot {
        CanFrame frame;
        std::uint64_t sequence = 0;
    };
    bool accepts(const CanFrame& frame) const noexcept;
    void enqueue(const CanFrame& frame, std::uint64_t sequence, double stamp) noexcept;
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

    // On CLOCK_MONOTONIC, untimed.
    VirtualCanNetwork() = default;
    // On `clock` (it must outlive the network), timed at `bitrate` bit/s (0: untimed).
    explicit VirtualCanNetwork(ManualClock& clock, double bitrate = kDefaultCanBitrate) noexcept
        : clock_(&clock),
          manual_(&clock),
          wire_(bitrate > 0.0 ? bitrate : 1.0),
          timed_(bitrate > 0.0) {}
    VirtualCanNetwork(const VirtualCanNetwork&) = delete;
    VirtualCanNetwork& operator=(const VirtualCanNetwork&) = delete;

    // Not real-time. The reference stays valid for the network's lifetime.
    VirtualCanEndpoint& addEndpoint();
    // `responder` serves `endpoint` when the network is pumped.
    void attachResponder(VirtualCanEndpoint& endpoint, CanResponder& responder);
    // One observer of every send (nullptr: none).
    void setTransmitObserver(CanTransmitObserver* observer) noexcept { observer_ = observer; }

    // Timed: runs the bus up to the clock's now. Untimed: serves every responder, in the
    // global order of the frames they have queued, until their queues are empty.
    // Re-entrant calls do nothing.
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

    bool timed() const noexcept { return timed_; }
    double bitrate() const noexcept { return timed_ ? wire_.bitrate() : 0.0; }
    // Timed: seconds the wire was occupied and bits sent, since construction.
    double wireBusySeconds() const noexcept { return wire_.busySeconds(); }
    std::uint64_t wireBits() const noexcept { return wire_.bits(); }
    // Timed: the time the simulation has reached (<= the clock's now).
    double simulatedTime() const noexcept { return sim_time_; }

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
    void deliver(int sender, const CanFrame& frame, double stamp) noexcept;
    void releaseDelayed(double time) noexcept;
    void putOnWire(int sender, const CanFrame& frame, double time) noexcept;
    double sendTime() const noexcept;
    // Timed: the simulation up to `until`; stops early once `waiting` has a frame.
    void runUntil(double until, const VirtualCanEndpoint* waiting) noexcept;
    void serveResponders() noexcept;
    CanResponder* nextTimer(double& time) const noexcept;

    std::vector<std::unique_ptr<VirtualCanEndpoint>> endpoints_;
    const MonotonicClock* clock_ = &systemMonotonicClock();
    ManualClock* manual_ = nullptr;
    CanTransmitObserver* observer_ = nullptr;
    VirtualCanWire wire_{1.0};
    bool timed_ = false;
    bool simulating_ = false;  // inside runUntil(): sends happen at event_time_
    double sim_time_ = -kNever;
    double event_time_ = 0.0;
    bool bus_off_ = false;
    bool pumping_ = false;
    std::uint64_t sequence_ = 0;
    FrameRule drop_;
    FrameRule delay_;
    std::array<DelayedFrame, kMaxDelayed> delayed_{};
};

}  // namespace exo::hal
