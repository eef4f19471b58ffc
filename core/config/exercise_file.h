#pragma once
// Exercises in YAML:
//   exercise:
//     name: reach-and-return
//     duration: 40            # s
//     ramp_in: 5              # optional, s: the amplitude grows from 0 over this time
//     start_position: [0.0, 0.785]   # optional, rad
//     shoulder: {A: 0.314, B: 0.314, omega: 0.4, phi: 0.0}
//     elbow:    {A: 0.785, B: 0.314, omega: 0.5, phi: -1.5708}
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/exercise/exercise.h"

namespace exo {

Exercise parseExercise(const YAML::Node& root, const std::string& source);
// Throws ConfigError naming the file, the line and the key.
Exercise loadExerciseFile(const std::string& path);

}  // namespace exo
