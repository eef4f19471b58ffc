#include "core/config/controller_factory.h"

#include <stdexcept>

#include <fmt/format.h>

#include "core/control/nn_itsm_controller.h"

namespace exo {

std::unique_ptr<Controller> makeController(const RunConfig& config) {
    if (config.controller_kind == NnItsmController::kKind) {
        return std::make_unique<NnItsmController>(config.nn_itsm);
    }
    throw std::invalid_argument(fmt::format("unknown controller '{}' (known: nn-itsm)",
                                            config.controller_kind));
}

}  // namespace exo
