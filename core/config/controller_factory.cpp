#include "core/config/controller_factory.h"

#include <stdexcept>

#include <fmt/format.h>

#include "core/control/assessment_pd_controller.h"
#include "core/control/berghuis_controller.h"
#include "core/control/nn_itsm_controller.h"
#include "core/control/pd_gravity_controller.h"
#include "core/control/slotine_li_controller.h"

namespace exo {

ParamVector modelParameters(ModelEstimate estimate, const PlantChoice& plant) {
    switch (estimate) {
        case ModelEstimate::Zero:
            return ParamVector::Zero(makeLinearModel(plant)->parameterCount());
        case ModelEstimate::Device:
            return deviceParameters(plant);
        case ModelEstimate::Plant:
            return trueParameters(plant);
    }
    throw std::invalid_argument("unknown model estimate");
}

std::unique_ptr<Controller> makeController(const RunConfig& config) {
    PlantChoice plant;
    plant.params = config.plant;
    return makeController(config, plant);
}

std::unique_ptr<Controller> makeController(const RunConfig& config, const PlantChoice& plant) {
    const std::string& kind = config.controller_kind;
    if (kind == NnItsmController::kKind) {
        NnItsmParams p = config.nn_itsm;
        p.dt = config.period;
        return std::make_unique<NnItsmController>(p);
    }
    std::shared_ptr<const LinearModel> model = makeLinearModel(plant);
    if (kind == BerghuisController::kAdaptiveKind) {
        BerghuisParams p = config.berghuis;
        p.dt = config.period;
        return std::make_unique<BerghuisController>(
            p, model, modelParameters(p.initial_estimate, plant), true);
    }
    if (kind == BerghuisController::kKnownKind) {
        BerghuisParams p = config.berghuis_known;
        p.dt = config.period;
        return std::make_unique<BerghuisController>(p, model, trueParameters(plant), false);
    }
    if (kind == SlotineLiController::kKind) {
        SlotineLiParams p = config.slotine_li;
        p.dt = config.period;
        return std::make_unique<SlotineLiController>(p, model,
                                                     modelParameters(p.initial_estimate, plant));
    }
    if (kind == PdGravityController::kKind) {
        return std::make_unique<PdGravityController>(
            config.pd, model, modelParameters(config.pd.gravity_model, plant));
    }
    if (kind == AssessmentPdController::kKind) {
        if (plant.kind != PlantKind::Exo) {
            throw std::invalid_argument(
                "controller assessment-pd assesses a subject on the exoskeleton (--plant exo)");
        }
        return std::make_unique<AssessmentPdController>(
            config.assessment_pd, ArmDynamics::exoAlone(plant.params, plant.subject));
    }
    requireKnownControllerKind(kind);  // throws with the list
    throw std::invalid_argument(fmt::format("controller '{}' has no factory", kind));
}

}  // namespace exo
