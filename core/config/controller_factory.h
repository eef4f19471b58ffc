#pragma once
#include <memory>

#include "core/config/run_config.h"
#include "core/control/controller.h"

namespace exo {

// The controller named by config.controller_kind, with its parameters from config.
std::unique_ptr<Controller> makeController(const RunConfig& config);

}  // namespace exo
