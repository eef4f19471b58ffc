#include "core/config/exercise_file.h"

#include <cmath>

#include <fmt/format.h>

#include "core/config/yaml_fields.h"

namespace exo {

Exercise parseExercise(const YAML::Node& root, const std::string& source) {
    const YamlFields f(source);
    if (!root || !root.IsMap() || !root["exercise"]) {
        throw ConfigError(fmt::format("{}: expected a top-level 'exercise:' map", source));
    }
    f.allowOnly(root, "", {"exercise"});
    const YAML::Node node = root["exercise"];
    const std::string key = "exercise";
    f.allowOnly(node, key, {"name", "duration", "ramp_in", "start_position", "shoulder", "elbow"});
    Exercise e;
    f.read(node, key, "name", e.name);
    if (e.name.empty()) f.fail(node, "'exercise.name' is required");
    if (!node["duration"]) f.fail(node, "'exercise.duration' (seconds) is required");
    f.read(node, key, "duration", e.duration);
    f.read(node, key, "ramp_in", e.ramp_in);
    if (!std::isfinite(e.ramp_in) || e.ramp_in < 0.0) {
        f.fail(node["ramp_in"], fmt::format("'exercise.ramp_in' must be 0 (no ramp-in) or a "
                                            "positive number of seconds (got {})",
                                            e.ramp_in));
    }
    if (node["ramp_in"] && e.ramp_in >= e.duration) {
        f.fail(node["ramp_in"],
               fmt::format("'exercise.ramp_in' ({} s) must be shorter than 'exercise.duration' "
                           "({} s)",
                           e.ramp_in, e.duration));
    }
    if (node["start_position"]) {
        Vec2 start = Vec2::Zero();
        f.read(node, key, "start_position", start);
        e.start_position = start;
    }
    for (int j = 0; j < kJoints; ++j) {
        const std::string joint_key = key + "." + kJointNames[j];
        const YAML::Node joint = node[kJointNames[j]];
        if (!joint) {
            f.fail(node, fmt::format("'{}' with A, B, omega and phi is required", joint_key));
        }
        f.allowOnly(joint, joint_key, {"A", "B", "omega", "phi"});
        for (const char* name : {"A", "B", "omega"}) {
            if (!joint[name]) f.fail(joint, fmt::format("'{}.{}' is required", joint_key, name));
        }
        auto& s = e.joints[j];
        f.read(joint, joint_key, "A", s.A);
        f.read(joint, joint_key, "B", s.B);
        f.read(joint, joint_key, "omega", s.omega);
        f.read(joint, joint_key, "phi", s.phi);
    }
    return e;
}

Exercise loadExerciseFile(const std::string& path) {
    return parseExercise(loadYamlFile(path), path);
}

}  // namespace exo
