#pragma once
// The controller and plant parameters of a run, from the built-in defaults
// (the same values as resources/config/default.yaml) overridden by a YAML file that
// may give only some keys.
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/control/nn_itsm_params.h"
#include "core/model/plant_params.h"

namespace exo {

struct RunConfig {
    std::string controller_kind = "nn-itsm";
    NnItsmParams nn_itsm;
    PlantParams plant;
};

// Applies the keys present in `root` (sections "controller" and "plant"); throws
// ConfigError for unknown keys, wrong types, or values that fail validation.
void applyRunConfig(const YAML::Node& root, const std::string& source, RunConfig& config);
RunConfig loadRunConfig(const std::string& path);

}  // namespace exo
