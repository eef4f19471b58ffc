#pragma once
// The exoskeleton over CAN: two EPOS2 drives (CiA 402, current mode) behind
// ExoHardware. configure()/activate() talk SDO (not real-time); read() sends SYNC and
// collects both drives' TPDOs until a deadline, write() sends both RPDOs. Supervision
// in read(): EMCY, a fault statusword, a drive leaving "Operation enabled", bus-off,
// TPDOs missing for longer than missing_tpdo_cycles periods, heartbeat loss, an
// encoder jump: each puts the hardware in the safe state with the reason, in the cycle
// it is seen. Malformed frames (wrong length, unknown COB-ID) are counted and ignored.
// Works on any CanBus.
//
// One master per bus: configure() first listens for two master heartbeat periods,
// sending nothing, and refuses (throws, naming what it heard) when another master's
// SYNC, heartbeat, RPDOs, SDO requests or NMT commands for our drives are on the bus
// (hal/canopen/other_master.h).
//
// Time: every timeout (heartbeat consumer, missing TPDOs, SDO, CiA 402 transitions) is
// measured on the bus's clock (CanBus::clock(): CLOCK_MONOTONIC on SocketCAN) with the
// frames' receive timestamps, never counted in cycles: after a stall of the loop the
// first read() sees how long the drives have been silent. Reading and fault times are
// seconds on that clock since the last configure().
//
// The master's heartbeat (COB-ID 0x700 + master_node_id, state operational) goes out
// from read(), every master_heartbeat_ms of the bus clock, once the drives are enabled
// (activate()) and while the loop cycles: a stalled or killed loop stops it, and the
// drives, told by configure() to watch it (0x1016, read back), fault by themselves.
// The first heartbeat is the first cycle's: a CiA 301 consumer starts watching at the
// first heartbeat it receives, so the set-up's SDO exchanges are not timed.
#include <array>
#include <cstdint>
#include <string>

#include "core/hardware/exo_hardware.h"
#include "hal/can/can_bus.h"
#include "hal/can/can_counters.h"
#include "hal/canopen/heartbeat_monitor.h"
#include "hal/cia402/cia402_driver.h"
#include "hal/epos2/drive_config.h"
#include "hal/epos2/epos2_setup.h"

namespace exo::hal {

class CanExo final : public ExoHardware {
  public:
    // `dt`: the control period; the missing-TPDO timeout is missing_tpdo_cycles of it.
    // `bus_name` names the bus in errors ("can0").
    CanExo(CanBus& bus, const DriveConfig& config, double dt, std::string bus_name = "the CAN bus");

    void configure() override;
    void activate() override;
    void deactivate() noexcept override;
    HardwareState state() const noexcept override { return state_; }
    const HardwareFault& fault() const noexcept override { return fault_; }

    HwStatus read(HardwareReading& out) noexcept override;
    HwStatus write(const Vec2& torque) noexcept override;
    void enterSafeState(FaultCode code, const char* reason) noexcept override;
    Vec2 torqueLimits() const noexcept override;

    // Any thread, any time (see can_counters.h). queue_drops: RPDO/SYNC sends refused
    // because the transmit queue was full, plus the frames the transport's receive
    // queue lost (CanBusCounters::dropped) since configure().
    CanCounters counters() const noexcept { return counters_.snapshot(); }
    const epos2::DriveIdentity& identity(int joint) const { return identity_[joint]; }
    // The bus-clock time of the last configure(): reading and fault times count from it.
    double clockEpoch() const noexcept { return epoch_; }

  private:
    struct Channel {
        bool got_status_position = false;
        bool got_velocity_current = false;
        std::uint16_t statusword = 0;
        // A TPDO1 came since the first cycle after configure()/activate(): until then
        // `statusword` is the set-up's, not the enabled drive's.
        bool status_since_start = false;
        std::int32_t position = 0;
        std::int32_t velocity = 0;
        std::int16_t current = 0;
        int missing_cycles = 0;
        double last_feedback = 0.0;  // s, bus clock: the last cycle with both TPDOs
        bool have_position = false;
        double last_q = 0.0;
        double last_q_time = 0.0;  // s, bus clock
    };

    void requireOnlyMaster();
    void configureDrives();
    void collectFeedback() noexcept;
    void dispatch(const CanFrame& frame) noexcept;
    int jointOfNode(int node) const noexcept;
    void supervise(HardwareReading& out) noexcept;
    void superviseFeedback(int joint) noexcept;
    void produceHeartbeat() noexcept;
    void sendRpdo(int joint, std::uint16_t controlword, std::int16_t current_ma) noexcept;
    CanStatus transmit(const CanFrame& frame) noexcept;
    bool checkSend(CanStatus status) noexcept;
    [[gnu::format(printf, 5, 6)]] void trip(FaultCode code, int joint, std::uint32_t detail,
                                            const char* format, ...) noexcept;
    void runStateMachine(int joint, cia402::Target target);
    std::string driveName(int joint) const;

    CanBus& bus_;
    std::string bus_name_;
    const MonotonicClock& clock_;
    DriveConfig config_;
    double dt_;
    HardwareState state_ = HardwareState::Unconfigured;
    HardwareFault fault_;
    double epoch_ = 0.0;                  // s, bus clock at the last configure()
    double now_ = 0.0;                    // s, bus clock: the time of the current (last) sample
    bool first_cycle_ = true;             // the next read() restarts the TPDO-silence clocks
    bool heartbeat_on_ = false;           // from activate() to the next configure()
    bool heartbeat_started_ = false;      // the first cycle after activate() sends one at once
    double next_master_heartbeat_ = 0.0;  // s, bus clock
    CanFrame master_heartbeat_;           // built once: the cycle only sends it
    std::uint64_t bus_dropped_seen_ = 0;  // CanBusCounters::dropped already counted
    std::array<Channel, kJoints> channels_{};
    // s, bus clock: when configure() sent each drive NMT start. A heartbeat the drive sent
    // before it handled the start may still say pre-operational: one producer period of
    // grace (a drive emulator in another process shows it).
    std::array<double, kJoints> nmt_started_at_{};
    canopen::HeartbeatMonitor<kJoints> heartbeat_;
    AtomicCanCounters counters_;
    std::array<epos2::DriveIdentity, kJoints> identity_;
};

}  // namespace exo::hal
