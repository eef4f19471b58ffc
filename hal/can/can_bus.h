#pragma once
// The CAN transport seen by the CANopen master and the drive emulator. Two
// implementations: SocketCanBus (Linux raw PF_CAN socket) and VirtualCanBus (in-process).
// send() and receive() are real-time safe: non-blocking or bounded by a deadline,
// noexcept, no allocation. open() may throw with a clear reason.
#include <cstdint>

#include "hal/can/can_frame.h"
#include "hal/clock/monotonic_clock.h"

namespace exo::hal {

enum class CanStatus : std::uint8_t {
    Ok,
    WouldBlock,  // nothing to receive before the deadline / transmit queue full (ENOBUFS)
    BusOff,      // controller bus-off or interface down
    Closed,      // not open
    Error,       // any other failure (errno kept by the implementation)
};

struct CanFilter {
    std::uint32_t id = 0;
    std::uint32_t mask = 0;  // frame accepted when (frame.id & mask) == (id & mask)
};

struct CanBusCounters {
    std::uint64_t sent = 0;
    std::uint64_t received = 0;
    std::uint64_t send_would_block = 0;  // ENOBUFS / full queue
    std::uint64_t error_frames = 0;
    std::uint64_t dropped = 0;  // frames the transport lost or filtered out
};

class CanBus {
  public:
    virtual ~CanBus() = default;
    virtual CanStatus send(const CanFrame& frame) noexcept = 0;
    // Waits until a frame arrives or `deadline` (seconds on clock()) passes; a deadline
    // in the past polls. A received frame carries its receive time on clock().
    virtual CanStatus receive(CanFrame& frame, double deadline) noexcept = 0;
    // Replaces the receive filters (empty: accept everything). Not real-time.
    virtual void setFilters(const CanFilter* filters, int count) = 0;
    virtual const CanBusCounters& counters() const noexcept = 0;
    // The clock of receive deadlines and frame timestamps, which the CANopen master
    // measures its timeouts on. CLOCK_MONOTONIC unless the transport says otherwise.
    virtual const MonotonicClock& clock() const noexcept { return systemMonotonicClock(); }
};

}  // namespace exo::hal
