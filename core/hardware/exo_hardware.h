#pragma once
// The exoskeleton as the session runtime sees it, whatever is behind it: the simulator,
// or two EPOS2 drives on a CAN bus. The interface lives in core (the runtime consumes
// it); hal/ implements it, so the dependency arrow stays core <- hal. read() and write() are called
// on the real-time thread once per control period: noexcept, no allocation, no locks, no logging.
//
// Lifecycle and what each state means physically:
//   Unconfigured  nothing set up; amplifiers off, brakes engaged.
//   Configured    communication up and drives parameterised (PDO mapping, current
//                 mode); amplifiers disabled ("switched on" at most), brakes engaged.
//   Active        amplifiers enabled ("operation enabled"), brakes released: joint
//                 torque commands are applied.
//   Error         a fault was detected: amplifiers disabled, zero current, brakes
//                 engaged (the safe state).
//
// The contract every backend keeps (tests/hal/test_hardware_contract.cpp checks it on
// each of them):
//   configure()      any state -> Configured (Active is deactivated first); the only way
//                    out of Error: it clears fault(). On failure it throws with the
//                    reason and leaves Unconfigured (Error stays Error, fault kept).
//   activate()       Configured -> Active; any other state throws (from Error:
//                    configure() first), the state unchanged. It starts the enable
//                    sequence: the amplifiers enabled, then the brakes released. Where
//                    that takes time (CAN: CiA 402 by PDO, the brake's release delay) it
//                    goes on in the cycles that follow, within enableTimeLimit(); until
//                    HardwareReading::brake says Released, the torque written holds the
//                    arm on engaged brakes (the hold the session computes).
//   engageBrake()    Active: the brakes commanded on while the torque written is still
//                    applied (the first half of a controlled stop, IEC 60204-1 category
//                    1); after brakeEngageDelay() the reading says Engaged and
//                    enterSafeState(None) takes the current off without a drop.
//   deactivate()     Active -> Configured, safe state; Unconfigured, Configured and
//                    Error stay as they are (a fault is kept until configure()).
//   read()           Unconfigured: HwStatus::NotActive, `out` untouched. Otherwise one
//                    sample: Ok, or Fault when in Error (the sample is still filled).
//   write()          Active: Ok (Fault if the command or the hardware failed);
//                    Error: Fault; Unconfigured, Configured: NotActive. Never applied
//                    outside Active. A non-finite torque -> Error (NonFiniteCommand).
//   enterSafeState() zero torque from now on, from any state, and the brakes commanded on
//                    (category 0 when they were released: they fall on after their delay).
//                    With a code: Error with the reason, unless already in Error. code None
//                    (an orderly stop): Active -> Configured; other states unchanged (not
//                    out of Error).
//   fault()          code None unless in Error; the first fault is kept: later trips
//                    and enterSafeState() calls change neither its code nor its message.
#include <array>
#include <cstdint>

#include "core/math/types.h"

namespace exo {

enum class HardwareState : std::uint8_t { Unconfigured, Configured, Active, Error };

// The holding brakes as the hardware knows them: what was commanded, and whether its delay
// has passed. Engaged: the joints cannot move; Released: the torque written moves them.
enum class BrakeState : std::uint8_t { Engaged, Releasing, Released, Engaging };

enum class HwStatus : std::uint8_t {
    Ok,
    NotActive,  // write() refused: commands are taken only in the Active state
    Fault,      // the hardware is in (or just went to) the Error state; see fault()
};

enum class FaultCode : std::uint16_t {
    None = 0,
    DriveFault,        // a drive reported a fault (statusword / EMCY)
    DriveEmergency,    // EMCY frame
    HeartbeatLost,     // a drive's heartbeat timed out
    MissingFeedback,   // TPDOs missing for too many cycles
    BusOff,            // CAN controller bus-off / interface down
    EncoderJump,       // implausible position step
    NonFiniteCommand,  // NaN / inf torque command
    Communication,     // any other transport failure
    SafetyTrip,        // the session's safety supervisor tripped (limits, tracking, ...)
    EmergencyStop,     // the operator's emergency stop
};

// Fixed-size so that the real-time thread can fill it without allocating.
struct HardwareFault {
    FaultCode code = FaultCode::None;
    int joint = -1;                   // 0-based, -1 when not joint-specific
    double time = 0.0;                // s, the backend's clock (as HardwareReading::time)
    std::uint32_t detail = 0;         // e.g. EMCY error code, statusword
    std::array<char, 160> message{};  // NUL-terminated, human readable
};

struct HardwareReading {
    // s since the last configure(), on the backend's own clock: the plant's simulated
    // time (SimulatedExo); the CAN bus's monotonic clock at the cycle's SYNC (CanExo:
    // CLOCK_MONOTONIC on SocketCAN, the emulated drives' time on the virtual bus). Not
    // the session clock, which the runtime keeps.
    double time = 0.0;
    Vec2 q = Vec2::Zero();        // rad, joint side
    Vec2 dq = Vec2::Zero();       // rad/s
    Vec2 current = Vec2::Zero();  // A, motor current (actual; 0 for the simulator)
    // N m, joint side: the torque the actuators really gave over the last period. CanExo:
    // the drives' measured current (EPOS2 0x6078) times kt * gear * efficiency;
    // SimulatedExo: what the plant received, after the actuator limits (0 when braked).
    Vec2 torque_measured = Vec2::Zero();
    std::array<std::uint16_t, kJoints> statusword{};  // CiA 402 statusword (0 for the simulator)
    BrakeState brake = BrakeState::Engaged;
    // Each joint's zero is known (CAN: the drive homed since its power-on, statusword bit
    // 15; the simulator: always).
    std::array<bool, kJoints> referenced{true, true};
    // A limit switch at the joint's low or high end is active (CAN: the drives' digital
    // inputs; the simulator: never).
    std::array<bool, kJoints> limit_low{};
    std::array<bool, kJoints> limit_high{};
};

class ExoHardware {
  public:
    virtual ~ExoHardware() = default;

    // Non-real-time lifecycle; throw std::runtime_error with a reason on failure.
    virtual void configure() = 0;
    virtual void activate() = 0;
    // Safe state from any state; never throws.
    virtual void deactivate() noexcept = 0;
    virtual HardwareState state() const noexcept = 0;
    virtual const HardwareFault& fault() const noexcept = 0;

    // Real-time: one sample per control period.
    virtual HwStatus read(HardwareReading& out) noexcept = 0;
    // Real-time: joint torques (N m), applied until the next write. Refused outside Active.
    // The backend clamps to torqueLimits().
    virtual HwStatus write(const Vec2& torque) noexcept = 0;
    // Real-time: the safe state now (zero current, amplifiers off, brakes on) -> Error
    // with the given reason, or Configured when code is None (an orderly stop).
    virtual void enterSafeState(FaultCode code, const char* reason) noexcept = 0;

    virtual Vec2 torqueLimits() const noexcept = 0;

    // Real-time: the controlled stop's first half (see the contract above). Outside Active
    // it does nothing.
    virtual void engageBrake() noexcept = 0;
    // s: the longest the enable sequence after activate() may take before the brakes are
    // released (0: at once, in activate() itself); and the brakes' engage delay, which a
    // controlled stop waits for and the safe state's report names.
    virtual double enableTimeLimit() const noexcept = 0;
    virtual double brakeEngageDelay() const noexcept = 0;
};

}  // namespace exo
