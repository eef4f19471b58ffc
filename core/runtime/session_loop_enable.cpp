// SessionLoop's enable window and hand-over, on the real-time thread: the hold carries the arm
// while the drives enable and the brakes release, the controller takes over (with an approach,
// the hold's share handed over gradually), and the window's timeout.
#include "core/runtime/session_loop.h"

namespace exo {

bool SessionLoop::enabling(const HardwareReading& reading, HwStatus read_status, double t,
                           double woke, std::uint32_t flags) noexcept {
    const bool released = reading.brake == BrakeState::Released;
    if (released && !brakes_released_noted_) {
        brakes_released_noted_ = true;
        enable_time_ = static_cast<double>(schedule_index_) * params_.period;
        if (enable_cycles_ > 0) {
            publishEvent(makeEvent(t, EventCode::BrakesReleased, -1, enable_time_, 0.0,
                                   "drives enabled and brakes released %.0f ms after enable: "
                                   "the hold carries the arm",
                                   enable_time_ * 1e3));
        }
    }
    const bool exercise_due = params_.approach.enabled || t >= -1e-9;
    if (released && exercise_due && !stop_before_handover_) {
        handed_over_ = true;
        if (params_.approach.enabled) {
            if (!anchorApproach(reading, t)) return false;
            if (hold_ && params_.hold.enabled) transfer_.emplace(params_.hold);
        }
        return true;
    }
    // The window closes where the approach (without one: the exercise) was to start.
    const double window_end = params_.approach.enabled ? -planned_approach_.duration() : 0.0;
    if (!released && !stop_before_handover_ && t >= window_end - 1e-9) {
        abort(makeEvent(t, EventCode::HardwareFault, -1, hardware_.enableTimeLimit(), 0.0,
                        "enable: the drives did not release the brakes within %.0f ms of "
                        "enable (%s)",
                        hardware_.enableTimeLimit() * 1e3,
                        hardware_.state() == HardwareState::Error ? hardware_.fault().message.data()
                                                                  : "no fault reported"),
              FaultCode::DriveFault);
        publish(t, trajectory_.exerciseTime(), reading, DesiredState{enable_posture_},
                ControlOutput{}, flags | kFlagSafeState);
        return false;
    }
    ControlOutput out;
    if (hold_ && params_.hold.enabled) {
        out.u = hold_->torque(reading.q, reading.dq, DesiredState{enable_posture_}, params_.period);
        hold_torque_ = out.u;
        hold_share_ = 1.0;
    }
    superviseAndWrite(t, reading, read_status, enable_posture_, out.u, woke, flags);
    publish(t, trajectory_.exerciseTime(), reading, DesiredState{enable_posture_}, out, flags);
    if (stop_before_handover_ && !finished()) {
        if (rest_reached_at_ < 0.0) rest_reached_at_ = t - params_.rest_hold_time;
        finishAtRest(reading, t);
    }
    return false;
}

ControlOutput SessionLoop::withHold(const ControlOutput& controller, const HardwareReading& reading,
                                    const DesiredState& desired) noexcept {
    if (!transfer_) return controller;
    const Vec2 hold = hold_->torque(reading.q, reading.dq, desired, params_.period);
    if (!transfer_begun_) {
        transfer_->begin(controller.u, hold);
        transfer_begun_ = true;
    }
    if (transfer_->released()) return controller;
    ControlOutput out = controller;
    hold_torque_ = transfer_->share().cwiseProduct(hold);
    hold_share_ = transfer_->share().maxCoeff();
    out.u = controller.u + hold_torque_;
    return out;
}

}  // namespace exo
