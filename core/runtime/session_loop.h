#pragma once
// One session's real-time loop: read -> controller step -> safety check -> write, at
// the control period, with the session state machine. It is the only code that closes
// the loop: paced by the wall clock (`realtime`) or free-running as fast as the
// consumers allow (simulations, tests).
//   idle -> preparing -> approaching -> running <-> pausing/paused -> stopping -> completed
//   a control gap over safety.max_control_gap -> stopping -> ended_early (smooth stop)
//   any other fault, a second long gap, or an emergency stop -> aborted (safe state).
// Session time t is the exercise's clock: negative on the approach, 0 where the exercise
// starts, so every figure "from the exercise's start" reads t as it is.
//
// The arm is held from the first cycle (arm_hold.h): while the hardware's enable sequence
// runs (brakes engaged, then releasing; state preparing) the torque is the hold's alone, at
// the posture measured then; from the hand-over (brakes released) the controller runs and a
// HoldTransfer blends the hold out as the controller proves it tracks. The enable sequence
// has a window of hardware.enableTimeLimit() before the approach's planned start, so t stays
// one clock: an enable that ends early starts a longer (slower) approach, one that does not
// end in its window aborts. Without an approach (seed 000's step start) there is no
// transfer: the hold carries the arm until t = 0 and the controller alone from then.
// Ends: a normal end engages the brakes first and takes the current off after their delay
// (category 1); a fault or an emergency stop takes it off at once (category 0).
// The emergency stop is a latched flag (CommandMailbox), read before the drives are
// enabled and first in every cycle.
// prepare() runs on the application thread (it may throw); run()/cycle() on the
// real-time thread: noexcept, no allocation, no locks, no logging. Everything the
// loop has to say goes out through the telemetry and event rings.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

#include "core/control/controller.h"
#include "core/exercise/trajectory.h"
#include "core/hardware/exo_hardware.h"
#include "core/hardware/fault_injector.h"
#include "core/runtime/arm_hold.h"
#include "core/runtime/command_mailbox.h"
#include "core/runtime/control_timing.h"
#include "core/runtime/loop_pacer.h"
#include "core/runtime/safety_supervisor.h"
#include "core/runtime/session_params.h"
#include "core/runtime/session_trajectory.h"
#include "core/runtime/spsc_ring.h"
#include "core/runtime/timing_stats.h"

namespace exo {

struct Injection {
    // Stall: the real-time thread held for `hold_s` (paced sessions: a machine's stall).
    // Stop: the therapist's Stop pressed at `time` on the exercise's own clock tau.
    enum class Kind : std::uint8_t { EmergencyStop, NonFiniteTorque, Hardware, Stall, Stop };
    double time = 0.0;  // s of session time (Stop: of tau; negative: on the approach)
    Kind kind = Kind::EmergencyStop;
    int fault_id = -1;  // for Kind::Hardware, from FaultInjector::faultId
    double hold_s = 0.0;
};

struct InjectionPlan {
    std::array<Injection, 8> items{};
    int count = 0;
};

struct SessionResult {
    SessionState final_state = SessionState::Idle;
    std::uint64_t cycles = 0;
    TimingFigures period_us, wakeup_latency_us, compute_us;
    std::uint64_t overruns = 0;
    long saturated_cycles = 0;
    std::uint64_t telemetry_dropped = 0;
    std::uint64_t events_dropped = 0;
    bool aborted = false;
    SessionEvent abort_event;  // why, when aborted
    bool ended_early = false;  // a timing fault ended the exercise; returned to rest
    SessionEvent fault_event;  // why, when ended early
    ControlTimingFigures control_timing;
    double approach_time = 0.0;  // s before the exercise's t = 0 (0: no approach)
    // The exercise's clock tau when the session ended: negative when it ended on the
    // approach, past the duration while the final stop slowed down.
    double exercise_time = 0.0;
    // s from activate() until the brakes were released (the hold carried the arm meanwhile);
    // negative when they never were.
    double enable_time = -1.0;
    // t when the controller took the arm over from the hold entirely; NaN when it never did
    // (or when no hold ran).
    double hold_released_at = 0.0;
    bool hold_used = false;
};

class SessionLoop {
  public:
    // An exercise, checked against the range of motion (throws std::invalid_argument).
    SessionLoop(ExoHardware& hardware, Controller& controller, const Exercise& exercise,
                double duration, const SessionParams& params, TelemetryRing& telemetry,
                EventRing& events, CommandMailbox& commands, FaultInjector* injector = nullptr,
                const InjectionPlan& plan = {});
    // Any trajectory (the caller checked it); `trajectory` must outlive the loop.
    SessionLoop(ExoHardware& hardware, Controller& controller, const Trajectory& trajectory,
                double duration, const SessionParams& params, TelemetryRing& telemetry,
                EventRing& events, CommandMailbox& commands, FaultInjector* injector = nullptr,
                const InjectionPlan& plan = {});

    // The hold that carries the arm from the first cycle (none: zero torque until the
    // controller runs, as seed 000 has it). Before prepare().
    void setHold(std::unique_ptr<ArmHold> hold) noexcept { hold_ = std::move(hold); }

    // Configure and enable the drives, check the start posture against the exercise
    // and the range of motion. Throws std::runtime_error with the reason (the hardware
    // is then in the safe state and the session Aborted). An emergency stop already
    // latched aborts it before the drives are enabled.
    void prepare();
    // Cycles until completed or aborted.
    void run() noexcept;
    // One cycle; false once the session has ended.
    bool cycle() noexcept;

    SessionState state() const noexcept { return state_.load(std::memory_order_acquire); }
    bool finished() const noexcept;
    // The rings' storage, which the loop's thread locks in memory (memory_lock.h).
    std::array<MemoryRegion, 2> ringStorage() const noexcept {
        return {telemetry_.storage(), events_.storage()};
    }
    // Valid once finished() (read from the application thread after join).
    SessionResult result() const;

  private:
    void setState(SessionState next, double t) noexcept;
    void publishEvent(const SessionEvent& e) noexcept;
    void abort(const SessionEvent& reason, FaultCode code) noexcept;
    void handleCommands(double t) noexcept;
    void applyInjections(double t) noexcept;
    void followTrajectoryPhase(double t, bool approaching) noexcept;
    void planApproach(const HardwareReading& reading);
    // At the hand-over: the approach from that cycle's reading to t = 0; false (aborted)
    // when the arm moved since prepare() checked the path.
    bool anchorApproach(const HardwareReading& reading, double t) noexcept;
    // Before the hand-over: the hold alone at the posture of the first cycle; true once the
    // brakes are released and the controller may run (and t has reached 0 without an
    // approach). Aborts when the enable window closes first.
    bool enabling(const HardwareReading& reading, HwStatus read_status, double t, double woke,
                  std::uint32_t flags) noexcept;
    // The torque to write: the controller's, blended with the hold while it hands over.
    ControlOutput withHold(const ControlOutput& controller, const HardwareReading& reading,
                           const DesiredState& desired) noexcept;
    // At rest after the hold time: the brakes engaged first, then the current off.
    void finishAtRest(const HardwareReading& reading, double t) noexcept;
    bool abortIfEmergencyStop(double t) noexcept;
    // The application window's watch (session_loop_window.cpp): when the GUI armed it, its
    // silence past safety.window_silence makes the smooth stop, ending ended_early.
    void watchWindow(double t, double woke) noexcept;
    void checkStartPosture(const HardwareReading& reading) const;
    // Grades the gap before this cycle's torque command; false when it must not be written.
    bool superviseControlGap(double t) noexcept;
    void publish(double t, double exercise_time, const HardwareReading& r, const DesiredState& d,
                 const ControlOutput& out, std::uint32_t flags) noexcept;
    // Supervision, then the write: false when the session was aborted.
    bool superviseAndWrite(double t, const HardwareReading& reading, HwStatus read_status,
                           const Vec2& q_des, const Vec2& u, double woke,
                           std::uint32_t& flags) noexcept;

    // Exactly one of `owned` and `trajectory` is set.
    SessionLoop(std::unique_ptr<const Trajectory> owned, ExoHardware& hardware,
                Controller& controller, const Trajectory* trajectory, double duration,
                const SessionParams& params, TelemetryRing& telemetry, EventRing& events,
                CommandMailbox& commands, FaultInjector* injector, const InjectionPlan& plan);
    // Free-running: wait (never drop) while the consumers catch up.
    void waitForTelemetryRoom() noexcept;

    std::unique_ptr<const Trajectory> owned_trajectory_;  // when made from an Exercise
    ExoHardware& hardware_;
    Controller& controller_;
    SessionParams params_;
    SessionTrajectory trajectory_;
    SafetySupervisor safety_;
    TelemetryRing& telemetry_;
    EventRing& events_;
    CommandMailbox& commands_;
    FaultInjector* injector_;
    InjectionPlan plan_;
    std::array<bool, 8> injected_{};
    Vec2 start_posture_;

    LoopPacer pacer_;
    TimingStats period_stats_, latency_stats_, compute_stats_;
    std::atomic<SessionState> state_{SessionState::Idle};
    std::uint64_t cycle_ = 0;
    std::uint64_t schedule_index_ = 0;  // cycles plus skipped deadlines
    // t = (schedule_index_ - approach_cycles_) * period: the enable window and the approach.
    std::int64_t approach_cycles_ = 0;
    std::int64_t enable_cycles_ = 0;  // the enable window (0: enabled in activate())
    QuinticMove planned_approach_;    // checked in prepare(), anchored at the hand-over
    std::unique_ptr<ArmHold> hold_;
    std::optional<HoldTransfer> transfer_;  // from the hand-over, with an approach
    bool activated_ = false;  // prepare() enabled the hardware: the brakes may be released
    bool handed_over_ = false;
    bool transfer_begun_ = false;
    Vec2 enable_posture_ = Vec2::Zero();  // what the hold holds before the hand-over
    double enable_time_ = -1.0;
    double hold_released_at_ = 0.0;
    bool brake_engaging_ = false;        // the controlled stop's first half
    double brake_engaging_since_ = 0.0;  // t
    bool brakes_released_noted_ = false;
    bool stop_before_handover_ = false;  // Stop while enabling: end where the arm is
    Vec2 hold_torque_ = Vec2::Zero();    // this cycle's part of u_cmd, for the sample
    double hold_share_ = 0.0;            // the larger joint's share
    double last_wake_ = 0.0;
    std::uint64_t overruns_ = 0;
    ControlTimingMonitor timing_;
    double last_write_at_ = -1.0;  // monotonic s of the last torque command written
    double stall_hold_s_ = 0.0;    // an injected stall still to hold
    bool fault_stop_ = false;      // a long control gap: the smooth stop, then ended early
    SessionEvent fault_event_;
    std::uint64_t last_heartbeats_ = 0;
    double last_heartbeat_at_ = 0.0;  // monotonic s: the watchdog measures time, not cycles
    std::uint64_t last_window_beats_ = 0;
    double last_window_beat_at_ = 0.0;  // monotonic s
    bool nan_injected_ = false;
    double rest_reached_at_ = -1.0;
    bool aborted_ = false;
    SessionEvent abort_event_;
};

}  // namespace exo
