#include "core/runtime/session_loop.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

namespace exo {
namespace {

FaultCode faultCodeFor(EventCode code) noexcept {
    switch (code) {
        case EventCode::NonFinite:
            return FaultCode::NonFiniteCommand;
        case EventCode::HardwareFault:
            return FaultCode::DriveFault;
        default:
            return FaultCode::SafetyTrip;
    }
}

}  // namespace

SessionLoop::SessionLoop(ExoHardware& hardware, Controller& controller, const Exercise& exercise,
                         double duration, const SessionParams& params, TelemetryRing& telemetry,
                         EventRing& events, CommandMailbox& commands, FaultInjector* injector,
                         const InjectionPlan& plan)
    : SessionLoop(
          [&] {
              validateExercise(exercise, params.safety.range_of_motion);
              return std::make_unique<const ExerciseTrajectory>(exercise);
          }(),
          hardware, controller, nullptr, duration, params, telemetry, events, commands, injector,
          plan) {}

SessionLoop::SessionLoop(ExoHardware& hardware, Controller& controller,
                         const Trajectory& trajectory, double duration, const SessionParams& params,
                         TelemetryRing& telemetry, EventRing& events, CommandMailbox& commands,
                         FaultInjector* injector, const InjectionPlan& plan)
    : SessionLoop(nullptr, hardware, controller, &trajectory, duration, params, telemetry, events,
                  commands, injector, plan) {}

SessionLoop::SessionLoop(std::unique_ptr<const Trajectory> owned, ExoHardware& hardware,
                         Controller& controller, const Trajectory* trajectory, double duration,
                         const SessionParams& params, TelemetryRing& telemetry, EventRing& events,
                         CommandMailbox& commands, FaultInjector* injector,
                         const InjectionPlan& plan)
    : owned_trajectory_(std::move(owned)),
      hardware_(hardware),
      controller_(controller),
      params_(params),
      trajectory_(owned_trajectory_ ? *owned_trajectory_ : *trajectory, duration,
                  params.pause_ramp_time, params.return_speed),
      safety_(params.safety, hardware.torqueLimits()),
      telemetry_(telemetry),
      events_(events),
      commands_(commands),
      injector_(injector),
      plan_(plan),
      start_posture_((owned_trajectory_ ? *owned_trajectory_ : *trajectory).start()),
      pacer_(params.period, params.realtime, params.wake_spin_us * 1e-6),
      timing_(params.safety, params.period) {
    params_.validate();
}

bool SessionLoop::finished() const noexcept {
    const SessionState s = state();
    return s == SessionState::Completed || s == SessionState::Aborted ||
           s == SessionState::EndedEarly;
}

void SessionLoop::publishEvent(const SessionEvent& e) noexcept { events_.push(e); }

void SessionLoop::setState(SessionState next, double t) noexcept {
    const SessionState previous = state_.load(std::memory_order_relaxed);
    if (previous == next) return;
    state_.store(next, std::memory_order_release);
    publishEvent(makeEvent(t, EventCode::StateChanged, -1, static_cast<double>(previous),
                           static_cast<double>(next), "%s -> %s", toString(previous),
                           toString(next)));
}

void SessionLoop::abort(const SessionEvent& reason, FaultCode code) noexcept {
    if (hardware_.state() == HardwareState::Error) {
        // The hardware found the fault itself: keep its own code and message (copied:
        // enterSafeState writes the message it is given into the same record).
        const HardwareFault own = hardware_.fault();
        hardware_.enterSafeState(own.code, own.message.data());
    } else {
        hardware_.enterSafeState(code, reason.message.data());
    }
    aborted_ = true;
    abort_event_ = reason;
    publishEvent(reason);
    const double delay = hardware_.brakeEngageDelay();
    if (!activated_) {
        publishEvent(makeEvent(reason.t, EventCode::SafeStateReached, -1, -1.0, 0.0,
                               "safe state: the drives were not enabled; the brakes stayed on"));
    } else if (delay > 0.0) {
        publishEvent(makeEvent(reason.t, EventCode::SafeStateReached, -1, delay, 0.0,
                               "safe state: current off and amplifiers disabled at once; brakes "
                               "commanded on, holding after their %.0f ms delay",
                               delay * 1e3));
    } else {
        publishEvent(makeEvent(reason.t, EventCode::SafeStateReached, -1, 0.0, 0.0,
                               "safe state: zero current, amplifiers off, brakes on"));
    }
    setState(SessionState::Aborted, reason.t);
}

bool SessionLoop::abortIfEmergencyStop(double t) noexcept {
    if (finished() || !commands_.emergencyStopRequested()) return false;
    abort(makeEvent(t, EventCode::EmergencyStop, -1, 0.0, 0.0, "emergency stop"),
          FaultCode::EmergencyStop);
    return true;
}

void SessionLoop::handleCommands(double t) noexcept {
    if (abortIfEmergencyStop(t)) return;
    if (commands_.takeStop()) {
        if (!handed_over_) {
            // Nothing has moved yet: end where the arm is, brakes first.
            if (!stop_before_handover_) {
                publishEvent(makeEvent(t, EventCode::StopRequested, -1, 0.0, 0.0,
                                       "stop requested before the exercise began: the "
                                       "brakes hold the arm where it is"));
            }
            stop_before_handover_ = true;
        } else if (const TrajectoryPhase p = trajectory_.phase();
                   p != TrajectoryPhase::Decelerating && p != TrajectoryPhase::Returning &&
                   p != TrajectoryPhase::AtRest) {
            publishEvent(makeEvent(t, EventCode::StopRequested, -1, 0.0, 0.0,
                                   "stop requested: the smooth stop and the return to rest"));
            trajectory_.stop();
        } else {
            trajectory_.stop();
        }
    }
    SessionCommand command;
    while (commands_.take(command)) {
        if (!handed_over_) continue;  // the trajectory starts at the hand-over
        switch (command) {
            case SessionCommand::Pause:
                trajectory_.pause();
                break;
            case SessionCommand::Resume:
                trajectory_.resume();
                break;
            case SessionCommand::Stop:
            case SessionCommand::EmergencyStop:
                break;  // latched flags, never queued (command_mailbox.h)
        }
    }
}

void SessionLoop::applyInjections(double t) noexcept {
    for (int i = 0; i < plan_.count; ++i) {
        const Injection& inj = plan_.items[i];
        const double clock = inj.kind == Injection::Kind::Stop ? trajectory_.exerciseTime() : t;
        if (injected_[i] || clock + 1e-9 < inj.time) continue;
        injected_[i] = true;
        switch (inj.kind) {
            case Injection::Kind::EmergencyStop:
                commands_.post(SessionCommand::EmergencyStop);
                break;
            case Injection::Kind::NonFiniteTorque:
                nan_injected_ = true;
                break;
            case Injection::Kind::Hardware:
                if (injector_ != nullptr) injector_->inject(inj.fault_id);
                break;
            case Injection::Kind::Stall:
                if (params_.realtime) stall_hold_s_ = inj.hold_s;  // free-running: no clock
                break;
            case Injection::Kind::Stop:
                commands_.post(SessionCommand::Stop);
                break;
        }
    }
}

void SessionLoop::followTrajectoryPhase(double t, bool approaching) noexcept {
    switch (trajectory_.phase()) {
        case TrajectoryPhase::Running:
        case TrajectoryPhase::Resuming:
            setState(approaching ? SessionState::Approaching : SessionState::Running, t);
            break;
        case TrajectoryPhase::Pausing:
            setState(SessionState::Pausing, t);
            break;
        case TrajectoryPhase::Paused:
            setState(SessionState::Paused, t);
            break;
        case TrajectoryPhase::Decelerating:
        case TrajectoryPhase::Returning:
            setState(SessionState::Stopping, t);
            break;
        case TrajectoryPhase::AtRest:
            setState(SessionState::Stopping, t);
            if (rest_reached_at_ < 0.0) rest_reached_at_ = t;
            break;
    }
}

void SessionLoop::publish(double t, double exercise_time, const HardwareReading& r,
                          const DesiredState& d, const ControlOutput& out,
                          std::uint32_t flags) noexcept {
    TelemetrySample s;
    s.cycle = cycle_;
    s.t = t;
    s.exercise_time = exercise_time;
    s.q = r.q;
    s.dq = r.dq;
    s.q_des = d.q;
    s.dq_des = d.dq;
    s.u_cmd = out.u;
    const Vec2 limits = hardware_.torqueLimits();
    s.u = aborted_ ? Vec2::Zero() : Vec2(out.u.cwiseMax(-limits).cwiseMin(limits));
    s.u_model = out.u_model;
    s.u_robust = out.u_robust;
    s.u_meas = r.torque_measured;
    s.u_hold = hold_torque_;
    s.hold_share = hold_share_;
    s.statusword = r.statusword;
    s.s_norm = out.s_norm;
    s.w_norm = out.w_norm;
    const auto params = controller_.parameters();
    s.parameter_count =
        static_cast<std::uint8_t>(std::min<std::size_t>(params.size(), kMaxLoggedParameters));
    for (int i = 0; i < s.parameter_count; ++i) s.parameters[i] = params[i];
    s.state = state();
    s.flags = flags;
    if (params_.wait_for_consumers) waitForTelemetryRoom();
    telemetry_.push(s);
}

void SessionLoop::waitForTelemetryRoom() noexcept {
    while (telemetry_.writeAvailable() == 0) std::this_thread::yield();
}

bool SessionLoop::cycle() noexcept {
    if (finished()) return false;
    if (cycle_ == 0) {
        pacer_.start();
        last_heartbeats_ = commands_.heartbeats();
        last_heartbeat_at_ = monotonicSeconds();
        last_window_beats_ = commands_.windowBeats();
        last_window_beat_at_ = last_heartbeat_at_;
    }
    const WakeUp wake = pacer_.waitNextCycle();
    if (cycle_ > 0) period_stats_.add((wake.woke - last_wake_) * 1e6);
    last_wake_ = wake.woke;
    if (params_.realtime) latency_stats_.add((wake.woke - wake.deadline) * 1e6);
    const long missed = wake.overrun ? 1 + wake.skipped : 0;
    overruns_ += static_cast<std::uint64_t>(missed);
    schedule_index_ += static_cast<std::uint64_t>(wake.skipped);
    const bool rate_lost = params_.realtime && timing_.onDeadlines(1 + wake.skipped, missed);

    // Session time follows the schedule, skipped deadlines included; 0 where the exercise
    // starts, after the enable window and the approach.
    const double t =
        static_cast<double>(static_cast<std::int64_t>(schedule_index_) - approach_cycles_) *
        params_.period;
    // The emergency stop first: a latched flag, so nothing queued or lost holds it back.
    abortIfEmergencyStop(t);
    HardwareReading reading;
    const HwStatus read_status = hardware_.read(reading);
    if (cycle_ == 0) enable_posture_ = reading.q;
    applyInjections(t);
    if (stall_hold_s_ > 0.0) {  // an injected stall: the thread held, as a busy PC holds it
        const double until = monotonicSeconds() + stall_hold_s_;
        stall_hold_s_ = 0.0;
        while (monotonicSeconds() < until) {
        }
    }
    if (!finished()) handleCommands(t);
    if (!finished()) watchWindow(t, wake.woke);
    if (rate_lost && !finished()) {
        abort(makeEvent(t, EventCode::MissedDeadlines, -1, timing_.missedShare(),
                        params_.safety.max_missed_share,
                        "timing: %.0f %% of the last second's deadlines were missed (limit "
                        "%.0f %%)",
                        timing_.missedShare() * 100.0, params_.safety.max_missed_share * 100.0),
              FaultCode::SafetyTrip);
    }
    hold_torque_.setZero();
    hold_share_ = 0.0;
    if (finished()) {  // an emergency stop or a trip before the controller ran
        publish(t, trajectory_.exerciseTime(), reading, DesiredState{reading.q}, ControlOutput{},
                kFlagSafeState);
        compute_stats_.add((monotonicSeconds() - wake.woke) * 1e6);
        ++cycle_;
        ++schedule_index_;
        return false;
    }
    std::uint32_t flags = wake.overrun ? kFlagOverrun : 0u;
    if (!handed_over_ && !enabling(reading, read_status, t, wake.woke, flags)) {
        compute_stats_.add((monotonicSeconds() - wake.woke) * 1e6);
        ++cycle_;
        ++schedule_index_;
        return !finished();
    }
    const bool approaching = trajectory_.approaching();  // of the state `next` returns
    const double exercise_time = trajectory_.exerciseTime();
    const DesiredState desired = trajectory_.next(params_.period);
    followTrajectoryPhase(t, approaching);
    ControlOutput out =
        withHold(controller_.step({t, reading.q, reading.dq, desired}), reading, desired);
    if (nan_injected_) out.u.setConstant(std::numeric_limits<double>::quiet_NaN());
    superviseAndWrite(t, reading, read_status, desired.q, out.u, wake.woke, flags);
    publish(t, exercise_time, reading, desired, out, flags);
    if (transfer_ && !transfer_->released() && !finished()) {
        transfer_->advance((desired.q - reading.q).cwiseAbs(), params_.period);
        if (transfer_->released()) {
            hold_released_at_ = t;
            publishEvent(makeEvent(t, EventCode::HoldReleased, -1, 0.0, 0.0,
                                   "hold released: the controller carries the arm alone"));
        }
    }
    finishAtRest(reading, t);
    compute_stats_.add((monotonicSeconds() - wake.woke) * 1e6);
    ++cycle_;
    ++schedule_index_;
    return !finished();
}

bool SessionLoop::superviseAndWrite(double t, const HardwareReading& reading, HwStatus read_status,
                                    const Vec2& q_des, const Vec2& u, double woke,
                                    std::uint32_t& flags) noexcept {
    const std::uint64_t beats = commands_.heartbeats();
    if (beats != last_heartbeats_) {
        last_heartbeats_ = beats;
        last_heartbeat_at_ = woke;
    }
    CycleSignals signals;
    signals.t = t;
    signals.q = reading.q;
    signals.dq = reading.dq;
    signals.q_des = q_des;
    signals.u_cmd = u;
    signals.hardware_fault =
        read_status == HwStatus::Fault || hardware_.state() == HardwareState::Error;
    signals.fault = &hardware_.fault();
    signals.heartbeat_age = woke - last_heartbeat_at_;
    bool written = false;
    if (const auto trip = safety_.check(signals)) {
        abort(*trip, faultCodeFor(trip->code));
        flags |= kFlagSafeState;
    } else if (!superviseControlGap(t)) {
        flags |= kFlagSafeState;
    } else if (hardware_.write(u) == HwStatus::Fault) {
        abort(makeEvent(t, EventCode::HardwareFault, hardware_.fault().joint, 0.0, 0.0,
                        "hardware: %s", hardware_.fault().message.data()),
              FaultCode::DriveFault);
        flags |= kFlagSafeState;
    } else {
        written = true;
    }
    if (safety_.saturatedNow()) flags |= kFlagTorqueSaturated;
    return written;
}

void SessionLoop::finishAtRest(const HardwareReading& reading, double t) noexcept {
    if (aborted_ || finished() || rest_reached_at_ < 0.0 ||
        t - rest_reached_at_ < params_.rest_hold_time - 1e-9) {
        return;
    }
    const double delay = hardware_.brakeEngageDelay();
    if (!brake_engaging_) {
        brake_engaging_ = true;
        brake_engaging_since_ = t;
        hardware_.engageBrake();
        if (delay > 0.0) return;  // the current stays on until the brakes hold
    } else if (reading.brake != BrakeState::Engaged &&
               t - brake_engaging_since_ < 2.0 * delay + 0.05) {
        return;
    }
    if (fault_stop_) {
        hardware_.enterSafeState(FaultCode::None, "session ended early, back at rest");
        setState(SessionState::EndedEarly, t);
    } else {
        hardware_.enterSafeState(FaultCode::None, "session completed");
        setState(SessionState::Completed, t);
    }
}

bool SessionLoop::superviseControlGap(double t) noexcept {
    if (!params_.realtime) return true;  // free-running: no wall clock to miss
    const double now = monotonicSeconds();
    const double gap = now - last_write_at_;
    const bool first = last_write_at_ < 0.0;
    last_write_at_ = now;
    if (first) return true;
    const SafetyLimits& limits = params_.safety;
    switch (timing_.onGap(gap)) {
        case ControlTimingMonitor::Gap::Normal:
            return true;
        case ControlTimingMonitor::Gap::Stall:
            publishEvent(makeEvent(t, EventCode::ControlStall, -1, gap, limits.stall_warning,
                                   "timing: the control loop was held for %.0f ms (warning "
                                   "above %.0f ms)",
                                   gap * 1e3, limits.stall_warning * 1e3));
            return true;
        case ControlTimingMonitor::Gap::Long:
            // The drives hold the last current meanwhile: slow to a hold and return to rest.
            fault_stop_ = true;
            fault_event_ = makeEvent(t, EventCode::ControlGap, -1, gap, limits.max_control_gap,
                                     "timing: the control loop was held for %.0f ms (limit "
                                     "%.0f ms)",
                                     gap * 1e3, limits.max_control_gap * 1e3);
            publishEvent(fault_event_);
            trajectory_.stop();
            return true;
        case ControlTimingMonitor::Gap::SecondLong:
            abort(makeEvent(t, EventCode::ControlGap, -1, gap, limits.max_control_gap,
                            "timing: the control loop was held for %.0f ms again during the "
                            "smooth stop (limit %.0f ms)",
                            gap * 1e3, limits.max_control_gap * 1e3),
                  FaultCode::SafetyTrip);
            return false;
    }
    return true;
}

void SessionLoop::run() noexcept {
    while (cycle()) {
    }
}

SessionResult SessionLoop::result() const {
    SessionResult r;
    r.final_state = state();
    r.cycles = cycle_;
    r.period_us = period_stats_.figures();
    r.wakeup_latency_us = latency_stats_.figures();
    r.compute_us = compute_stats_.figures();
    r.overruns = overruns_;
    r.saturated_cycles = safety_.saturatedCycles();
    r.telemetry_dropped = telemetry_.dropped();
    r.events_dropped = events_.dropped();
    r.aborted = aborted_;
    r.abort_event = abort_event_;
    r.ended_early = !aborted_ && fault_stop_;
    r.fault_event = fault_event_;
    r.control_timing = timing_.figures();
    r.approach_time = static_cast<double>(approach_cycles_) * params_.period;
    r.exercise_time = trajectory_.exerciseTime();
    r.enable_time = enable_time_;
    r.hold_used = hold_ != nullptr && params_.hold.enabled;
    r.hold_released_at = transfer_ && transfer_->released()
                             ? hold_released_at_
                             : std::numeric_limits<double>::quiet_NaN();
    return r;
}

}  // namespace exo
