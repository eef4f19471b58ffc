#pragma once
// The clock that CAN timeouts (heartbeat consumer, missing TPDOs, SDO) and frame receive
// timestamps are measured on, in seconds. Injectable so that tests can stall the loop
// deterministically (ManualClock) while production runs on CLOCK_MONOTONIC. now() is
// real-time safe: noexcept, no allocation, no lock.

namespace exo::hal {

class MonotonicClock {
  public:
    virtual ~MonotonicClock() = default;
    // Seconds; never goes back.
    virtual double now() const noexcept = 0;
};

// CLOCK_MONOTONIC (clock_gettime): the clock of SocketCAN's receive timestamps.
class SystemMonotonicClock final : public MonotonicClock {
  public:
    double now() const noexcept override;
};

// One shared instance: the default clock of a bus.
const MonotonicClock& systemMonotonicClock() noexcept;

}  // namespace exo::hal
