#pragma once
// A simulated subject from a YAML file (issue 21): body figures and, per joint, a passive
// impedance and a reflex on top of the relaxed joint, so that an estimate can be checked
// against the truth:
//   subject:
//     mass: 80
//     height: 1.75
//     passive:
//       shoulder: {stiffness: 3.0, damping: 0.4, rest_angle: 0.2}
//       elbow: {stiffness: 6.0, damping: 0.6, rest_angle: 1.2}
//     reflex:
//       elbow: {gain: 2.0, threshold_velocity: 0.8}
// mass and height are required; every other key may be left out (zero).
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/model/plant_params.h"

namespace exo {

// The plausible range of each figure (larger values would no longer be an arm's, and would
// make the simulated plant stiff).
inline constexpr double kMaxSubjectStiffness = 200.0;  // N m / rad
inline constexpr double kMaxSubjectDamping = 20.0;     // N m s / rad (damping, reflex gain)
inline constexpr double kMaxReflexThreshold = 10.0;    // rad/s

// Throws ConfigError naming the file, the line and the key: unknown keys, wrong types,
// missing mass or height, values outside their range.
SubjectSpec parseSubjectFile(const YAML::Node& root, const std::string& source);
SubjectSpec loadSubjectFile(const std::string& path);

// What --subject takes: exo, s1, s2, MASS:HEIGHT (parseSubject) or FILE.yaml / FILE.yml.
SubjectSpec parseSubjectOrFile(const std::string& text);

}  // namespace exo
