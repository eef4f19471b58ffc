#pragma once
// The exoskeleton over CAN: two EPOS2 drives (CiA 402, current mode) behind ExoHardware, in the
// cycle and the sequences of hal/README.md. configure() talks SDO (not real-time); read()
// sends SYNC and collects both drives' TPDOs until a deadline, write() sends the synchronous
// current setpoints (RPDO1, applied at the next SYNC); the controlword and the brake go by the
// asynchronous RPDO2 (applied on arrival), so the enable, the brake and the stops act at once.
// Supervision in read(): EMCY (limit switches included), a fault statusword, a drive leaving
// "Operation enabled", a boot-up message (a drive power-cycled: its home is lost), bus-off,
// TPDOs missing for longer than missing_tpdo_cycles periods, heartbeat loss, an encoder jump:
// each puts the hardware in the safe state with the reason, in the cycle it is seen. Malformed
// frames (wrong length, unknown COB-ID) are counted and ignored. Works on any CanBus.
//
// Joint angles come through each joint's transmission (DriveJointConfig: direction and
// home_angle), the same direction on velocity, current and setpoint. configure() refuses,
// naming the joint and what to do, a drive not homed since its power-on (statusword bit 15)
// unless the purpose is commissioning, and one whose serial number is not the commissioned
// drive's when expected serials are given.
//
// Enable (activate(), then the cycle): with the SYNC cycle and the master's heartbeat running,
// CiA 402 to "operation enabled" by RPDO2 with the brake engaged, the statusword read back
// each cycle (within enable_timeout_s); one cycle of the hold torque written; the brake
// released; brake_release_delay_s later the reading says Released. engageBrake() and
// enterSafeState() are the two stops (exo_hardware.h).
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
// from read(), every master_heartbeat_ms of the bus clock, from activate() on and while the
// loop cycles: a stalled or killed loop stops it, and the drives, told by configure() to
// watch it (0x1016, read back), fault by themselves. The first heartbeat is the first cycle's:
// a CiA 301 consumer starts watching at the first heartbeat it receives, so the set-up's SDO
// exchanges are not timed.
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

// What configure() is for: a session needs the drives homed (and, when given, the
// commissioned drives); commissioning (homing, the direction check) needs neither.
enum class CanPurpose : std::uint8_t { Session, Commissioning };

class CanExo final : public ExoHardware {
  public:
    // `dt`: the control period; the missing-TPDO timeout is missing_tpdo_cycles of it.
    // `bus_name` names the bus in errors ("can0").
    CanExo(CanBus& bus, const DriveConfig& config, double dt, std::string bus_name = "the CAN bus");

    // Before configure(). Serial numbers of 0 are not checked.
    void setPurpose(CanPurpose purpose) noexcept { purpose_ = purpose; }
    void setExpectedSerials(const std::array<std::uint32_t, kJoints>& serials) noexcept {
        expected_serials_ = serials;
    }

    void configure() override;
    void activate() override;
    void deactivate() noexcept override;
    HardwareState state() const noexcept override { return state_; }
    const HardwareFault& fault() const noexcept override { return fault_; }

    HwStatus read(HardwareReading& out) noexcept override;
    HwStatus write(const Vec2& torque) noexcept override;
    void enterSafeState(FaultCode code, const char* reason) noexcept override;
    Vec2 torqueLimits() const noexcept override;
    void engageBrake() noexcept override;
    double enableTimeLimit() const noexcept override;
    double brakeEngageDelay() const noexcept override;

    // Any thread, any time (see can_counters.h). queue_drops: RPDO/SYNC sends refused
    // because the transmit queue was full, plus the frames the transport's receive
    // queue lost (CanBusCounters::dropped) since configure().
    CanCounters counters() const noexcept { return counters_.snapshot(); }
    const epos2::DriveIdentity& identity(int joint) const { return identity_[joint]; }
    // Commissioning (purpose Commissioning): one joint homed in the drive's own homing mode.
    // From Configured, prepareHoming() sets that drive up by SDO; activate() then enables it
    // alone in the cycle (the other stays off on its brake), releases its brake and starts the
    // homing; homing() follows it. Then engageBrake(), the engage delay, enterSafeState(None)
    // and finishHoming() (current mode back, by SDO).
    struct HomingProgress {
        enum class Stage : std::uint8_t { Idle, Starting, Running, Attained };
        Stage stage = Stage::Idle;
        int joint = -1;
        double started_at = 0.0;  // s since configure()
        // Where the drive left its switch (the switch methods) or last turned back (against a
        // stop), in the counts before homing, and its home (the index) in the same counts:
        // the distance from the switch to the index, which the commissioning record keeps.
        bool have_reference = false;
        bool reference_is_switch = false;  // the switch's edge, else where it turned back
        std::int32_t reference_counts = 0;
        bool have_index = false;
        std::int32_t index_counts = 0;
    };
    void prepareHoming(int joint);
    // Commissioning: which drives the next activate() enables (the direction check probes one
    // joint with the other on its brake). Both by default; configure() resets it.
    void setJointsInUse(const std::array<bool, kJoints>& in_use) noexcept { in_use_ = in_use; }
    void finishHoming();
    const HomingProgress& homing() const noexcept { return homing_; }

    // What configure() wrote and read back of the drive's own safety parameters.
    const epos2::DriveParameters& parameters(int joint) const { return parameters_[joint]; }
    const DriveConfig& config() const noexcept { return config_; }
    CanBus& bus() noexcept { return bus_; }
    // The bus-clock time of the last configure(): reading and fault times count from it.
    double clockEpoch() const noexcept { return epoch_; }

  private:
    // Where a drive is in the enable sequence and the stops (hal/README.md).
    enum class Phase : std::uint8_t {
        Off,        // amplifier off, brake engaged (or engaging after a safe state)
        Enabling,   // CiA 402 towards "operation enabled", brake engaged
        Holding,    // enabled, the hold's current on the engaged brake
        Releasing,  // brake released, its delay running
        Released,   // the torque written moves the joint
        Engaging,   // brake engaged, the current held for its delay
        Engaged,    // the brake holds; enterSafeState(None) takes the current off
        Homing,     // homing mode: the drive moves by itself to its home
        Homed,      // homing attained: the drive holds its home by itself
    };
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
        std::int32_t last_counts = 0;
        std::uint16_t inputs = 0;        // TPDO3: the digital inputs' functionalities
        double velocity_estimate = 0.0;  // rad/s, compact: from the positions
        Phase phase = Phase::Off;
        double phase_since = 0.0;  // s, bus clock
        bool in_use = false;       // activate() enables it (homing: one drive only)
        double last_motion = 0.0;  // counts per cycle, homing: to see where it turns back
        bool homing_on_switch = false;
        cia402::Driver driver = cia402::Driver(0.5);  // enable_timeout_s at configure()
    };

    void requireOnlyMaster();
    void configureDrives();
    void primeFeedback();
    void collectFeedback() noexcept;
    void dispatch(const CanFrame& frame) noexcept;
    int jointOfNode(int node) const noexcept;
    void supervise(HardwareReading& out) noexcept;
    void superviseFeedback(int joint) noexcept;
    void produceHeartbeat() noexcept;
    void decodeFeedback(int joint, const CanFrame& f) noexcept;
    void estimateVelocity(int joint, double q) noexcept;
    // The enable sequence and the brake's delays, each cycle after the TPDOs are in.
    void stepSequences() noexcept;
    void stepHoming(int joint) noexcept;
    void followHoming(int joint, std::int32_t previous_counts) noexcept;
    BrakeState brakeState() const noexcept;
    void sendSetpoint(int joint, std::int16_t current_ma) noexcept;
    void sendControl(int joint, std::uint16_t controlword, bool brake_released) noexcept;
    void requireReady(int joint, canopen::SdoClient& sdo);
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
    std::array<epos2::DriveParameters, kJoints> parameters_{};
    std::array<bool, kJoints> referenced_{};  // statusword bit 15 at configure()
    int homing_joint_ = -1;                   // prepareHoming() .. finishHoming()
    std::array<bool, kJoints> in_use_{true, true};
    HomingProgress homing_;
    CanPurpose purpose_ = CanPurpose::Session;
    std::array<std::uint32_t, kJoints> expected_serials_{};
};

}  // namespace exo::hal
