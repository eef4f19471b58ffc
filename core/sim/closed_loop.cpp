#include "core/sim/closed_loop.h"

#include <cmath>

namespace exo {

long runClosedLoop(Simulator& sim, Controller& controller, const Exercise& exercise,
                   double duration, std::span<StepObserver* const> observers) {
    return runClosedLoop(sim, controller, ExerciseTrajectory(exercise), duration, observers);
}

long runClosedLoop(Simulator& sim, Controller& controller, const Trajectory& trajectory,
                   double duration, std::span<StepObserver* const> observers) {
    sim.reset(trajectory.start(), Vec2::Zero());
    controller.reset();
    const long steps = std::lround(duration / sim.dt());
    StepRecord record;
    for (long k = 0; k < steps; ++k) {
        record.index = k;
        record.t = static_cast<double>(k) * sim.dt();
        record.measured = sim.measure();
        record.desired = trajectory.at(record.t);
        record.control =
            controller.step({record.t, record.measured.q, record.measured.dq, record.desired});
        record.u_applied = sim.step(record.control.u);
        record.parameters = controller.parameters();
        for (StepObserver* o : observers) o->onStep(record);
    }
    return steps;
}

}  // namespace exo
