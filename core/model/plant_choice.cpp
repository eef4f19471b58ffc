#include "core/model/plant_choice.h"

#include <stdexcept>

#include <fmt/format.h>

#include "core/model/arm_dynamics.h"
#include "core/model/exo_regressor.h"
#include "core/model/payload_arm_regressor.h"

namespace exo {

PlantKind parsePlantKind(const std::string& text) {
    if (text == "exo") return PlantKind::Exo;
    if (text == "payload-arm") return PlantKind::PayloadArm;
    throw std::invalid_argument(fmt::format(
        "unknown plant '{}': expected exo (the exoskeleton + subject) or payload-arm (the "
        "horizontal arm of seed 001)",
        text));
}

const char* plantKindName(PlantKind kind) noexcept {
    return kind == PlantKind::Exo ? "exo" : "payload-arm";
}

std::unique_ptr<PlantDynamics> makeDynamics(const PlantChoice& plant) {
    if (plant.kind == PlantKind::PayloadArm) {
        return std::make_unique<PayloadArmDynamics>(plant.payload_arm.payload);
    }
    return std::make_unique<ArmDynamics>(plant.params, plant.subject);
}

std::unique_ptr<LinearModel> makeLinearModel(const PlantChoice& plant) {
    if (plant.kind == PlantKind::PayloadArm) return std::make_unique<PayloadArmRegressor>();
    return std::make_unique<ExoRegressor>(plant.params.gravity, plant.params.friction);
}

ParamVector trueParameters(const PlantChoice& plant) {
    if (plant.kind == PlantKind::PayloadArm) {
        return ParamVector::Constant(1, plant.payload_arm.payload);
    }
    return ExoRegressor::parametersOf(ArmDynamics(plant.params, plant.subject.body));
}

ParamVector deviceParameters(const PlantChoice& plant) {
    if (plant.kind == PlantKind::PayloadArm) return ParamVector::Zero(1);
    return ExoRegressor::parametersOf(ArmDynamics(plant.params, std::nullopt));
}

}  // namespace exo
