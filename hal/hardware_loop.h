#pragma once
// The headless session loop over any ExoHardware, as fast as possible: read ->
// controller.step -> write, one StepRecord per period for the same observers as the
// simulator's closed loop (metrics, CSV, CAN log). The same code runs the sim,
// can-emulated and can:IFACE backends.
#include <span>

#include "core/control/controller.h"
#include "core/exercise/trajectory.h"
#include "core/hardware/exo_hardware.h"
#include "core/sim/closed_loop.h"

namespace exo::hal {

struct HardwareLoopResult {
    long steps = 0;
    bool faulted = false;
    HardwareFault fault;  // when faulted
};

// configure(), activate(), `duration` seconds (dt per step), then deactivate(). The
// controller's integrators are reset, its learned state kept. Stops at the first
// step whose read() or write() reports a fault (that step is not recorded). Throws
// what configure()/activate() throw.
HardwareLoopResult runHardwareLoop(ExoHardware& hardware, Controller& controller,
                                   const Trajectory& trajectory, double duration, double dt,
                                   std::span<StepObserver* const> observers);

}  // namespace exo::hal
