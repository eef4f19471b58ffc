#include "hal/hardware_loop.h"

#include <algorithm>
#include <cmath>

namespace exo::hal {

HardwareLoopResult runHardwareLoop(ExoHardware& hardware, Controller& controller,
                                   const Trajectory& trajectory, double duration, double dt,
                                   std::span<StepObserver* const> observers) {
    hardware.configure();
    hardware.activate();
    controller.reset();
    const Vec2 limits = hardware.torqueLimits();
    const long steps = std::lround(duration / dt);
    HardwareLoopResult result;
    HardwareReading reading;
    StepRecord record;
    for (long k = 0; k < steps; ++k) {
        if (hardware.read(reading) == HwStatus::Fault) break;
        record.index = k;
        record.t = static_cast<double>(k) * dt;
        record.measured = {reading.q, reading.dq};
        record.desired = trajectory.at(record.t);
        record.control = controller.step({record.t, reading.q, reading.dq, record.desired});
        if (hardware.write(record.control.u) == HwStatus::Fault) break;
        for (int j = 0; j < kJoints; ++j) {
            record.u_applied[j] = std::clamp(record.control.u[j], -limits[j], limits[j]);
        }
        record.parameters = controller.parameters();
        for (StepObserver* o : observers) o->onStep(record);
        result.steps = k + 1;
    }
    result.faulted = hardware.state() == HardwareState::Error;
    if (result.faulted) result.fault = hardware.fault();
    hardware.deactivate();
    return result;
}

}  // namespace exo::hal
