#pragma once
// The controller and plant parameters of a run, from the built-in defaults
// (the same values as resources/config/default.yaml) overridden by a YAML file that
// may give only some keys.
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/control/assessment_pd_params.h"
#include "core/control/model_based_params.h"
#include "core/control/nn_itsm_params.h"
#include "core/model/plant_params.h"

namespace exo {

// nn-itsm|berghuis|berghuis-known|slotine-li|pd|assessment-pd
inline constexpr const char* kControllerKinds[] = {"nn-itsm",    "berghuis", "berghuis-known",
                                                   "slotine-li", "pd",       "assessment-pd"};
// Throws std::invalid_argument listing the known kinds when `kind` is none of them.
void requireKnownControllerKind(const std::string& kind);

struct RunConfig {
    // The control period, s: declared once (`session.period`); the controllers, the
    // plant, the drives and the metrics all take it from here.
    double period = 0.001;
    std::string controller_kind = "nn-itsm";
    NnItsmParams nn_itsm;
    // The seed-001 controllers, each in its own section of "controller" (its kind's name).
    BerghuisParams berghuis;
    BerghuisParams berghuis_known;
    SlotineLiParams slotine_li;
    PdGravityParams pd;
    AssessmentPdParams assessment_pd;  // the passive stretch assessment's (issue 21)
    PlantParams plant;
    // assessment.end_feel_torque: N m per joint at which an assessment's stretch ends (the
    // patient's end-feel, core/exercise/end_feel_watch.h).
    Vec2 end_feel_torque = Vec2(10.0, 8.0);
};

// Applies the keys present in `root` (sections "controller", "plant" and "assessment", and
// `session.period`); throws ConfigError for unknown keys, wrong types, values that fail
// validation, or a `controller.dt` that differs from `session.period`.
void applyRunConfig(const YAML::Node& root, const std::string& source, RunConfig& config);
RunConfig loadRunConfig(const std::string& path);

}  // namespace exo
