#pragma once
// The wire of the timed virtual bus: frames waiting to be sent, each from the time its
// sender queued it, and the one frame on the wire. When the wire is free, every waiting
// frame that is ready takes part in arbitration and the lowest identifier wins (CAN's
// bitwise arbitration: dominant 0 beats recessive 1; a base frame beats an extended one
// with the same leading 11 bits); it then occupies the wire for frameBits() at the
// bitrate. Same identifier: the first queued. Real-time safe: fixed capacity.
#include <array>
#include <cstdint>
#include <limits>

#include "hal/can/can_frame.h"

namespace exo::hal {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

class VirtualCanWire {
  public:
    static constexpr int kCapacity = 512;

    struct Frame {
        CanFrame frame;
        int sender = -1;
        double ready = 0.0;  // s: queued for transmission
        double start = 0.0;  // s: won arbitration
        double end = 0.0;    // s: the last bit (intermission included): receivable
        std::uint64_t order = 0;
    };

    explicit VirtualCanWire(double bitrate) noexcept : bitrate_(bitrate) {}

    // False when the transmit queue is full.
    bool queue(const CanFrame& frame, int sender, double ready) noexcept;
    // The next thing the wire does: the frame on it ends, or arbitration starts one.
    double nextEvent() const noexcept;
    // At `time` (== nextEvent()): starts the arbitration winner (false), or takes the
    // finished frame off the wire into `done` (true).
    bool step(double time, Frame& done) noexcept;
    void clear() noexcept;

    double bitrate() const noexcept { return bitrate_; }
    int waiting() const noexcept { return count_; }
    bool busy() const noexcept { return on_wire_; }
    // Totals since construction: seconds the wire was occupied and the bits sent.
    double busySeconds() const noexcept { return busy_seconds_; }
    std::uint64_t bits() const noexcept { return bits_; }

  private:
    int winner(double time) const noexcept;
    double earliestReady() const noexcept;

    double bitrate_;
    std::array<Frame, kCapacity> waiting_{};
    int count_ = 0;
    bool on_wire_ = false;
    Frame current_;
    double free_at_ = -kNever;
    std::uint64_t next_order_ = 0;
    double busy_seconds_ = 0.0;
    std::uint64_t bits_ = 0;
};

// The key CAN arbitration compares: the lower wins.
std::uint64_t arbitrationKey(const CanFrame& frame) noexcept;

}  // namespace exo::hal
