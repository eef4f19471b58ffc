#pragma once
// What crosses the real-time boundary of a session: one telemetry sample per control
// cycle and the session's events. Plain fixed-size structs: the real-time thread fills
// them without allocating; consumers (recorder, plots, log) read them on their threads.
#include <array>
#include <cstdint>

#include "core/math/types.h"

namespace exo {

inline constexpr int kMaxLoggedParameters = 16;

enum class SessionState : std::uint8_t {
    Idle,
    Preparing,  // drives being enabled, start posture checked
    Running,
    Pausing,  // desired trajectory slowing to a hold
    Paused,
    Stopping,  // smooth return to rest
    Completed,
    Aborted,  // safe state after a fault or an emergency stop
    // Appended, never inserted: the log and the events store these values.
    Approaching,  // from the measured posture to the exercise's state at t = 0 (t < 0)
    EndedEarly,   // a timing fault ended the exercise; the arm was returned to rest
};
inline constexpr std::uint8_t kLastSessionState =
    static_cast<std::uint8_t>(SessionState::EndedEarly);

const char* toString(SessionState state) noexcept;

// Bits of TelemetrySample::flags.
enum TelemetryFlag : std::uint32_t {
    kFlagTorqueSaturated = 1u << 0,
    kFlagOverrun = 1u << 1,
    kFlagSafeState = 1u << 2,
};

struct TelemetrySample {
    std::uint64_t cycle = 0;
    double t = 0.0;  // s since the session started
    Vec2 q = Vec2::Zero();
    Vec2 dq = Vec2::Zero();
    Vec2 q_des = Vec2::Zero();
    Vec2 dq_des = Vec2::Zero();
    Vec2 u = Vec2::Zero();         // applied (after limits)
    Vec2 u_cmd = Vec2::Zero();     // commanded: the controller's, blended with the hold
    Vec2 u_model = Vec2::Zero();   // model part (NN-ITSM: u_NN; seed 001: the Y theta term)
    Vec2 u_robust = Vec2::Zero();  // robust part (NN-ITSM: u_SM; seed 001: the feedback)
    Vec2 u_meas = Vec2::Zero();    // what the drives measured, N m (simulator: plant input)
    double s_norm = 0.0;
    double w_norm = 0.0;
    std::array<double, kMaxLoggedParameters> parameters{};
    std::uint8_t parameter_count = 0;
    SessionState state = SessionState::Idle;
    std::uint32_t flags = 0;
    // Each drive's CiA 402 statusword as read this cycle (0 on the simulator). For the
    // live display; the session log does not store it.
    std::array<std::uint16_t, kJoints> statusword{};
    // The exercise's own clock tau at this sample: negative on the approach, held by a
    // pause, past the duration only while the final stop slows down. For the live
    // display's exercise clock; the session log does not store it (t and the events
    // imply it).
    double exercise_time = 0.0;
    // The arm's hold (arm_hold.h): its part of u_cmd this cycle (u_cmd = u_model + u_robust +
    // u_hold), and the larger joint's share of the hold (1: all of it, 0: none). The log does
    // not store them: u_hold is u_cmd - u_model - u_robust there.
    Vec2 u_hold = Vec2::Zero();
    double hold_share = 0.0;
};

enum class EventCode : std::uint16_t {
    StateChanged = 1,  // values = {previous, next} SessionState
    SafeStateReached,
    StopRequested,   // the therapist's Stop: the smooth stop and the return to rest
    StartRefused,    // prepare() failed (drives, posture, approach): the message says why
    BrakesReleased,  // the enable sequence's end: value1 its time, s; the hold carries the arm
    HoldReleased,    // the controller took the arm over from the hold entirely
    // Safety trips
    PositionLimit = 100,
    VelocityLimit,
    TorqueSaturation,
    TrackingError,
    NonFinite,      // value1: what was not finite (NonFiniteSignal)
    HardwareFault,  // value1: the drive's own error code (0: none)
    Overruns,
    CommandWatchdog,
    EmergencyStop,
    // Timing of the control loop (the gap between two torque commands written)
    ControlStall,     // a warning: values = {gap, stall_warning} s
    ControlGap,       // a gap over max_control_gap: the smooth stop, or the safe state
    MissedDeadlines,  // too many deadlines missed in a 1 s window: the safe state
    // Recorder / persistence
    TelemetryDropped = 200,
    WriteFailed,
};

const char* toString(EventCode code) noexcept;

// NonFinite's value1, so that the event can be worded without its message.
enum class NonFiniteSignal : int { Position, Velocity, Desired, Torque };

struct SessionEvent {
    double t = 0.0;
    EventCode code = EventCode::StateChanged;
    int joint = -1;                   // -1 when not joint-specific
    std::array<double, 2> values{};   // e.g. measured value, limit
    std::array<char, 160> message{};  // NUL-terminated
};

}  // namespace exo
