#include "core/runtime/device_loop.h"

#include <cmath>

#include "core/runtime/loop_pacer.h"
#include "core/runtime/safety_supervisor.h"

namespace exo {

DeviceLoop::DeviceLoop(ExoHardware& hardware, CommandMailbox& commands, double period,
                       bool realtime, const DeviceLimits& limits) noexcept
    : hardware_(hardware),
      commands_(commands),
      period_(period),
      realtime_(realtime),
      limits_(limits) {}

void DeviceLoop::fail(DeviceRunResult& result, const SessionEvent& event, FaultCode code) noexcept {
    if (hardware_.state() == HardwareState::Error) {
        const HardwareFault own = hardware_.fault();
        hardware_.enterSafeState(own.code, own.message.data());
    } else {
        hardware_.enterSafeState(code, event.message.data());
    }
    result.ok = false;
    result.event = event;
}

bool DeviceLoop::supervise(const HardwareReading& r, HwStatus status, double t,
                           DeviceRunResult& result) noexcept {
    if (commands_.emergencyStopRequested()) {
        fail(result, makeEvent(t, EventCode::EmergencyStop, -1, 0.0, 0.0, "emergency stop"),
             FaultCode::EmergencyStop);
        return false;
    }
    if (status == HwStatus::Fault || hardware_.state() == HardwareState::Error) {
        fail(result,
             makeEvent(t, EventCode::HardwareFault, hardware_.fault().joint, 0.0, 0.0,
                       "hardware: %s", hardware_.fault().message.data()),
             FaultCode::DriveFault);
        return false;
    }
    for (int j = 0; j < kJoints; ++j) {
        if (!std::isfinite(r.q[j]) || !std::isfinite(r.dq[j])) {
            fail(result,
                 makeEvent(t, EventCode::NonFinite, j, 0.0, 0.0, "%s: a non-finite reading",
                           kJointNames[j]),
                 FaultCode::SafetyTrip);
            return false;
        }
        if (std::fabs(r.dq[j]) > limits_.velocity) {
            fail(result,
                 makeEvent(t, EventCode::VelocityLimit, j, r.dq[j], limits_.velocity,
                           "%s moved at %.2f rad/s (commissioning limit %.2f rad/s)",
                           kJointNames[j], std::fabs(r.dq[j]), limits_.velocity),
                 FaultCode::SafetyTrip);
            return false;
        }
        if (std::fabs(r.q[j] - start_[j]) > limits_.travel) {
            fail(result,
                 makeEvent(t, EventCode::PositionLimit, j, r.q[j] - start_[j], limits_.travel,
                           "%s travelled %.2f rad from where it began (commissioning limit "
                           "%.2f rad)",
                           kJointNames[j], std::fabs(r.q[j] - start_[j]), limits_.travel),
                 FaultCode::SafetyTrip);
            return false;
        }
    }
    if (t > limits_.timeout) {
        fail(result,
             makeEvent(t, EventCode::HardwareFault, -1, t, limits_.timeout,
                       "not done within %.0f s", limits_.timeout),
             FaultCode::SafetyTrip);
        return false;
    }
    return true;
}

void DeviceLoop::finish(Vec2 torque, double t, DeviceRunResult& result) noexcept {
    LoopPacer pacer(period_, realtime_);
    pacer.start();
    hardware_.engageBrake();
    const double until = t + 2.0 * hardware_.brakeEngageDelay() + 0.05;
    for (double now = t; now < until; now += period_) {
        pacer.waitNextCycle();
        HardwareReading r;
        const HwStatus status = hardware_.read(r);
        if (!supervise(r, status, now, result)) return;
        if (r.brake == BrakeState::Engaged) break;
        hardware_.write(torque);  // held until the brakes hold
        ++result.cycles;
    }
    hardware_.enterSafeState(FaultCode::None, "commissioning step done");
    result.ok = true;
    result.event = makeEvent(t, EventCode::StateChanged, -1, 0.0, 0.0, "done");
}

DeviceRunResult DeviceLoop::run(DeviceProcedure& procedure) noexcept {
    DeviceRunResult result;
    LoopPacer pacer(period_, realtime_);
    pacer.start();
    bool first = true;
    for (double t = 0.0;; t += period_) {
        pacer.waitNextCycle();
        HardwareReading r;
        const HwStatus status = hardware_.read(r);
        if (first) {
            start_ = r.q;
            first = false;
        }
        result.duration = t;
        if (!supervise(r, status, t, result)) return result;
        Vec2 torque = Vec2::Zero();
        const bool more = procedure.step(r, t, torque);
        if (!more) {
            if (const char* why = procedure.failure()) {
                fail(result, makeEvent(t, EventCode::HardwareFault, -1, 0.0, 0.0, "%s", why),
                     FaultCode::SafetyTrip);
                return result;
            }
            finish(torque, t, result);
            return result;
        }
        if (!torque.allFinite() || hardware_.write(torque) == HwStatus::Fault) {
            fail(result,
                 makeEvent(t, EventCode::HardwareFault, hardware_.fault().joint, 0.0, 0.0,
                           "hardware: %s", hardware_.fault().message.data()),
                 FaultCode::DriveFault);
            return result;
        }
        ++result.cycles;
    }
}

}  // namespace exo
