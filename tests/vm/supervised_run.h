#pragma once
// The guest tests' session: the supervised SessionLoop (the one loop of every command),
// driven cycle by cycle on the test's thread for `duration` seconds of the exercise,
// each cycle's telemetry handed to the observers at once; the arm held as a session holds it
// (the hold on `plant`'s model, handed over to the controller), from the enable sequence on.
#include <cmath>
#include <span>

#include "core/exercise/trajectory.h"
#include "core/hardware/exo_hardware.h"
#include "core/model/plant_choice.h"
#include "core/runtime/arm_hold.h"
#include "core/runtime/session_loop.h"
#include "core/runtime/telemetry_record.h"

namespace exo::hal {

struct SupervisedRun {
    long steps = 0;  // cycles that ran under control (not the one that found a fault)
    bool faulted = false;
    HardwareFault fault;  // when faulted: the hardware's own
    SessionResult session;
};

inline SupervisedRun runSupervised(ExoHardware& hardware, Controller& controller,
                                   const PlantChoice& plant, const Exercise& exercise,
                                   double duration, double dt,
                                   std::span<StepObserver* const> observers) {
    SessionParams params;
    params.period = dt;
    params.safety.range_of_motion = PlantParams{}.limits;
    TelemetryRing telemetry(1024);
    EventRing events(1024);
    CommandMailbox commands;
    const ExerciseTrajectory trajectory(exercise);
    SessionLoop loop(hardware, controller, trajectory, duration, params, telemetry, events,
                     commands);
    loop.setHold(armHoldFor(plant, params.hold));
    loop.prepare();
    SupervisedRun run;
    const long cycles = std::lround(duration / dt);
    TelemetrySample s;
    SessionEvent e;
    for (long k = 0; k < cycles && loop.cycle(); ++k) {
        while (telemetry.pop(s)) {
            if ((s.flags & kFlagSafeState) != 0u) continue;
            ++run.steps;
            const StepRecord r = toStepRecord(s);
            for (StepObserver* o : observers) o->onStep(r);
        }
        while (events.pop(e)) {
        }
    }
    while (telemetry.pop(s)) {
    }
    run.faulted = hardware.state() == HardwareState::Error;
    if (run.faulted) run.fault = hardware.fault();
    hardware.deactivate();
    run.session = loop.result();
    return run;
}

}  // namespace exo::hal
