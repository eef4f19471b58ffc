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
// prepare() runs on the application thread (it may throw); run()/cycle() on the
// real-time thread: noexcept, no allocation, no locks, no logging. Everything the
// loop has to say goes out through the telemetry and event rings.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>

#include "core/control/controller.h"
#include "core/exercise/trajectory.h"
#include "core/hardware/exo_hardware.h"
#include "core/hardware/fault_injector.h"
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

    // Configure and enable the drives, check the start posture against the exercise
    // and the range of motion. Throws std::runtime_error with the reason (the hardware
    // is then in the safe state and the session Aborted).
    void prepare();
    // Cycles until completed or aborted.
    void run() noexcept;
    // One cycle; false once the session has ended.
    bool cycle() noexcept;

    SessionState state() const noexcept { return state_.load(std::memory_order_acquire); }
    bool finished() const noexcept;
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
    // On the first cycle: the approach from that cycle's reading; false (aborted) when the
    // arm moved since prepare() checked the path.
    bool anchorApproach(const HardwareReading& reading, double t) noexcept;
    void checkStartPosture(const HardwareReading& reading) const;
    // Grades the gap before this cycle's torque command; false when it must not be written.
    bool superviseControlGap(double t) noexcept;
    void publish(double t, double exercise_time, const HardwareReading& r, const DesiredState& d,
                 const ControlOutput& out, std::uint32_t flags) noexcept;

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
    std::int64_t approach_cycles_ = 0;  // t = (schedule_index_ - approach_cycles_) * period
    QuinticMove planned_approach_;      // checked in prepare(), anchored on the first cycle
    double last_wake_ = 0.0;
    std::uint64_t overruns_ = 0;
    ControlTimingMonitor timing_;
    double last_write_at_ = -1.0;  // monotonic s of the last torque command written
    double stall_hold_s_ = 0.0;    // an injected stall still to hold
    bool fault_stop_ = false;      // a long control gap: the smooth stop, then ended early
    SessionEvent fault_event_;
    std::uint64_t last_heartbeats_ = 0;
    double last_heartbeat_at_ = 0.0;  // monotonic s: the watchdog measures time, not cycles
    bool nan_injected_ = false;
    double rest_reached_at_ = -1.0;
    bool aborted_ = false;
    SessionEvent abort_event_;
};

}  // namespace exo
