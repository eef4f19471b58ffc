#pragma once
// The exoskeleton over CAN: two EPOS2 drives (CiA 402, current mode) behind
// ExoHardware. configure()/activate() talk SDO (not real-time); read() sends SYNC and
// collects both drives' TPDOs until a deadline, write() sends both RPDOs. Supervision
// in read(): EMCY, a fault statusword, a drive leaving "Operation enabled", bus-off,
// TPDOs missing for N cycles, heartbeat loss, an encoder jump: each puts the hardware
// in the safe state with the reason, in the cycle it is seen. Malformed frames (wrong
// length, unknown COB-ID) are counted and ignored. Works on any CanBus.
#include <array>
#include <cstdint>
#include <string>

#include "core/hardware/exo_hardware.h"
#include "hal/can/can_bus.h"
#include "hal/canopen/heartbeat_monitor.h"
#include "hal/cia402/cia402_driver.h"
#include "hal/epos2/drive_config.h"
#include "hal/epos2/epos2_setup.h"

namespace exo::hal {

struct CanExoCounters {
    std::uint64_t cycles = 0;
    std::uint64_t wrong_length = 0;     // frames of a known COB-ID with a wrong length
    std::uint64_t unknown_cob_id = 0;   // frames nobody here expects
    std::uint64_t missed_feedback = 0;  // drive-cycles without both TPDOs
    std::uint64_t emcy = 0;
    std::uint64_t error_frames = 0;
    std::uint64_t send_would_block = 0;
};

class CanExo final : public ExoHardware {
  public:
    CanExo(CanBus& bus, const DriveConfig& config, double dt);

    void configure() override;
    void activate() override;
    void deactivate() noexcept override;
    HardwareState state() const noexcept override { return state_; }
    const HardwareFault& fault() const noexcept override { return fault_; }

    HwStatus read(HardwareReading& out) noexcept override;
    HwStatus write(const Vec2& torque) noexcept override;
    void enterSafeState(FaultCode code, const char* reason) noexcept override;
    Vec2 torqueLimits() const noexcept override;

    const CanExoCounters& counters() const noexcept { return counters_; }
    const epos2::DriveIdentity& identity(int joint) const { return identity_[joint]; }

  private:
    struct Channel {
        bool got_status_position = false;
        bool got_velocity_current = false;
        std::uint16_t statusword = 0;
        std::int32_t position = 0;
        std::int32_t velocity = 0;
        std::int16_t current = 0;
        int missing_cycles = 0;
        bool have_position = false;
        double last_q = 0.0;
    };

    void collectFeedback() noexcept;
    void dispatch(const CanFrame& frame) noexcept;
    int jointOfNode(int node) const noexcept;
    void supervise(HardwareReading& out) noexcept;
    void sendRpdo(int joint, std::uint16_t controlword, std::int16_t current_ma) noexcept;
    bool checkSend(CanStatus status) noexcept;
    [[gnu::format(printf, 5, 6)]] void trip(FaultCode code, int joint, std::uint32_t detail,
                                            const char* format, ...) noexcept;
    void runStateMachine(int joint, cia402::Target target);
    std::string driveName(int joint) const;

    CanBus& bus_;
    DriveConfig config_;
    double dt_;
    HardwareState state_ = HardwareState::Unconfigured;
    HardwareFault fault_;
    double now_ = 0.0;  // session clock: the time of the next sample
    std::array<Channel, kJoints> channels_{};
    canopen::HeartbeatMonitor<kJoints> heartbeat_;
    CanExoCounters counters_;
    std::array<epos2::DriveIdentity, kJoints> identity_;
};

}  // namespace exo::hal
