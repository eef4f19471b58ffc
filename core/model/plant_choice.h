#pragma once
// Which plant a run drives: the exoskeleton + subject (DESIGN.md section 5) or the
// horizontal payload arm of seed 001. Builds the dynamics the simulator integrates and
// the linear-in-parameters model the seed-001 controllers use, with its parameter sets.
#include <memory>
#include <string>

#include "core/model/linear_model.h"
#include "core/model/payload_arm.h"
#include "core/model/plant_dynamics.h"
#include "core/model/plant_params.h"

namespace exo {

enum class PlantKind { Exo, PayloadArm };

// "exo" or "payload-arm"; throws std::invalid_argument listing both otherwise.
PlantKind parsePlantKind(const std::string& text);
const char* plantKindName(PlantKind kind) noexcept;

struct PlantChoice {
    PlantKind kind = PlantKind::Exo;
    PlantParams params;   // exo: everything; payload arm: sensor noise, substeps, disturbance
    SubjectSpec subject;  // exo only
    PayloadArmParams payload_arm;  // payload arm only
};

std::unique_ptr<PlantDynamics> makeDynamics(const PlantChoice& plant);
std::unique_ptr<LinearModel> makeLinearModel(const PlantChoice& plant);

// The parameters of the plant as simulated (what a known-parameter controller uses).
ParamVector trueParameters(const PlantChoice& plant);
// What is known before a session: the device without its load (exo: no subject;
// payload arm: no payload).
ParamVector deviceParameters(const PlantChoice& plant);

}  // namespace exo
