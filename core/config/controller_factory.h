#pragma once
#include <memory>

#include "core/config/run_config.h"
#include "core/control/controller.h"
#include "core/model/plant_choice.h"

namespace exo {

// The controller named by config.controller_kind, with its parameters from config. The
// seed-001 controllers are model based: `plant` says which plant they drive (the
// exoskeleton without a subject when not given).
std::unique_ptr<Controller> makeController(const RunConfig& config);
std::unique_ptr<Controller> makeController(const RunConfig& config, const PlantChoice& plant);

// The parameter vector an estimate choice stands for on `plant`.
ParamVector modelParameters(ModelEstimate estimate, const PlantChoice& plant);

}  // namespace exo
