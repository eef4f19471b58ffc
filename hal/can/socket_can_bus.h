#pragma once
// CanBus over a Linux raw PF_CAN socket (SocketCAN), bound to one interface (can0, vcan0).
// Receives error frames (CAN_RAW_ERR_FILTER) and decodes them; bus-off and an interface
// taken down (ENETDOWN) report CanStatus::BusOff; a full transmit queue (ENOBUFS) reports
// WouldBlock and never blocks. Receive timestamps come from the kernel (SO_TIMESTAMPNS),
// moved onto CLOCK_MONOTONIC. send()/receive() are noexcept, allocation-free and log nothing.
#include <cstdint>
#include <string>

#include "hal/can/can_bus.h"

struct can_frame;

namespace exo::hal {

// What one SocketCAN error frame says (linux/can/error.h), decoded.
struct CanErrorInfo {
    bool tx_timeout = false;
    bool lost_arbitration = false;
    bool controller_problem = false;
    bool protocol_violation = false;
    bool transceiver_problem = false;
    bool no_ack = false;
    bool bus_off = false;
    bool bus_error = false;
    bool restarted = false;
    bool error_warning = false;  // controller reached the warning level (96 errors)
    bool error_passive = false;  // controller reached error-passive (128 errors)
    bool rx_overflow = false;    // controller lost received frames
    bool tx_overflow = false;
    std::uint8_t tx_error_count = 0;
    std::uint8_t rx_error_count = 0;
};

// Decodes an error frame as SocketCanBus delivers it (error = true, id = error class).
CanErrorInfo decodeCanErrorFrame(const CanFrame& frame) noexcept;

// Conversions between our frame and the kernel's struct can_frame.
void toSocketCanFrame(const CanFrame& frame, can_frame& out) noexcept;
CanFrame fromSocketCanFrame(const can_frame& in) noexcept;

// Error frames counted by kind, and the events that are not frames.
struct SocketCanErrorCounters {
    std::uint64_t bus_off = 0;
    std::uint64_t restarted = 0;
    std::uint64_t error_passive = 0;
    std::uint64_t error_warning = 0;
    std::uint64_t protocol_violation = 0;
    std::uint64_t no_ack = 0;
    std::uint64_t lost_arbitration = 0;
    std::uint64_t tx_timeout = 0;
    std::uint64_t bus_error = 0;
    std::uint64_t controller_overflow = 0;
    std::uint64_t interface_down = 0;      // ENETDOWN seen (the interface was taken down)
    std::uint64_t socket_rx_overflow = 0;  // frames the kernel dropped: our queue was full
};

class SocketCanBus final : public CanBus {
  public:
    static constexpr int kMaxFilters = 512;  // CAN_RAW_FILTER_MAX

    // Opens a raw CAN socket bound to `interface_name`. Throws std::runtime_error naming the
    // cause: no SocketCAN support in the kernel, no such interface, not a CAN interface,
    // interface down.
    explicit SocketCanBus(const std::string& interface_name);
    ~SocketCanBus() override;
    SocketCanBus(const SocketCanBus&) = delete;
    SocketCanBus& operator=(const SocketCanBus&) = delete;

    CanStatus send(const CanFrame& frame) noexcept override;
    CanStatus receive(CanFrame& frame, double deadline) noexcept override;
    void setFilters(const CanFilter* filters, int count) override;
    const CanBusCounters& counters() const noexcept override { return counters_; }

    const SocketCanErrorCounters& errorCounters() const noexcept { return errors_; }
    // The errno of the last send/receive that returned CanStatus::Error (0: none).
    int lastErrno() const noexcept { return last_errno_; }
    // True from a bus-off error frame until the controller restarts or the link comes back.
    bool busOff() const noexcept { return bus_off_; }
    bool interfaceDown() const noexcept { return link_down_; }
    const std::string& interfaceName() const noexcept { return interface_name_; }
    // The socket, for an event loop that waits on several buses at once (poll for POLLIN).
    int fileDescriptor() const noexcept { return fd_; }

  private:
    CanStatus readOne(CanFrame& frame) noexcept;
    CanStatus noteError(int error_number) noexcept;
    void noteErrorFrame(const CanFrame& frame) noexcept;
    bool linkUp() const noexcept;

    std::string interface_name_;
    int fd_ = -1;
    int if_index_ = 0;
    bool bus_off_ = false;
    bool link_down_ = false;
    int last_errno_ = 0;
    double last_timestamp_ = 0.0;
    CanBusCounters counters_;
    SocketCanErrorCounters errors_;
};

}  // namespace exo::hal
