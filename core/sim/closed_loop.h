#pragma once
// The headless closed loop of `exorehab-cli simulate`: at each 1 ms step t_k, read the
// sensors, evaluate the desired trajectory, run the controller, apply the torque.
#include <span>

#include "core/control/controller.h"
#include "core/exercise/exercise.h"
#include "core/exercise/trajectory.h"
#include "core/sim/sensor_model.h"
#include "core/sim/simulator.h"

namespace exo {

struct StepRecord {
    long index = 0;
    double t = 0.0;
    Measurement measured;
    DesiredState desired;
    ControlOutput control;
    Vec2 u_applied = Vec2::Zero();  // after the actuator limits
    std::span<const double> parameters;
};

class StepObserver {
  public:
    virtual ~StepObserver() = default;
    virtual void onStep(const StepRecord& record) = 0;
};

// Resets the plant to the exercise's start posture at rest and the controller's
// integrators (its learned state is kept), then runs `duration` seconds.
// Returns the number of steps.
long runClosedLoop(Simulator& sim, Controller& controller, const Exercise& exercise,
                   double duration, std::span<StepObserver* const> observers);
// The same along any trajectory, from its start at rest.
long runClosedLoop(Simulator& sim, Controller& controller, const Trajectory& trajectory,
                   double duration, std::span<StepObserver* const> observers);

}  // namespace exo
