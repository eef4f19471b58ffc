#pragma once
// One control cycle as its consumers see it (metrics, CSV, parameter drift, CAN log),
// taken from the session's telemetry on the non-real-time side.
#include <span>

#include "core/control/controller.h"
#include "core/exercise/exercise.h"
#include "core/math/types.h"
#include "core/sim/sensor_model.h"

namespace exo {

struct StepRecord {
    long index = 0;
    double t = 0.0;
    Measurement measured;
    DesiredState desired;
    ControlOutput control;
    Vec2 u_applied = Vec2::Zero();   // after the actuator limits
    Vec2 u_measured = Vec2::Zero();  // what the drives measured (simulator: what the plant got)
    std::span<const double> parameters;
};

class StepObserver {
  public:
    virtual ~StepObserver() = default;
    virtual void onStep(const StepRecord& record) = 0;
};

}  // namespace exo
