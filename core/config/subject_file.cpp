#include "core/config/subject_file.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/config/yaml_fields.h"

namespace exo {
namespace {

bool endsWith(const std::string& text, const std::string& tail) {
    return text.size() >= tail.size() &&
           text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// Reads map[name] (when present) and checks it lies in [low, high].
void readInRange(const YamlFields& f, const YAML::Node& map, const std::string& key,
                 const char* name, double low, double high, const char* unit, double& out) {
    f.read(map, key, name, out);
    if (map[name] && !(std::isfinite(out) && out >= low && out <= high)) {
        f.fail(map[name], fmt::format("'{}.{}' must be between {} and {} {} (got {})", key, name,
                                      low, high, unit, out));
    }
}

void readPassive(const YamlFields& f, const YAML::Node& node, SubjectSpec& s) {
    const std::string key = "subject.passive";
    f.allowOnly(node, key, {"shoulder", "elbow"});
    for (int j = 0; j < kJoints; ++j) {
        const YAML::Node joint = node[kJointNames[j]];
        if (!joint) continue;
        const std::string k = key + "." + kJointNames[j];
        f.allowOnly(joint, k, {"stiffness", "damping", "rest_angle"});
        auto& z = s.impedance[j];
        readInRange(f, joint, k, "stiffness", 0.0, kMaxSubjectStiffness, "N m/rad", z.stiffness);
        readInRange(f, joint, k, "damping", 0.0, kMaxSubjectDamping, "N m s/rad", z.damping);
        readInRange(f, joint, k, "rest_angle", -std::numbers::pi, std::numbers::pi, "rad",
                    z.rest_angle);
    }
}

void readReflex(const YamlFields& f, const YAML::Node& node, SubjectSpec& s) {
    const std::string key = "subject.reflex";
    f.allowOnly(node, key, {"shoulder", "elbow"});
    for (int j = 0; j < kJoints; ++j) {
        const YAML::Node joint = node[kJointNames[j]];
        if (!joint) continue;
        const std::string k = key + "." + kJointNames[j];
        f.allowOnly(joint, k, {"gain", "threshold_velocity"});
        if (!joint["gain"]) f.fail(joint, fmt::format("'{}.gain' (N m s/rad) is required", k));
        auto& z = s.impedance[j];
        readInRange(f, joint, k, "gain", 0.0, kMaxSubjectDamping, "N m s/rad", z.reflex_gain);
        readInRange(f, joint, k, "threshold_velocity", 0.0, kMaxReflexThreshold, "rad/s",
                    z.reflex_threshold);
    }
}

}  // namespace

SubjectSpec parseSubjectFile(const YAML::Node& root, const std::string& source) {
    const YamlFields f(source);
    if (!root || !root.IsMap() || !root["subject"]) {
        throw ConfigError(fmt::format("{}: expected a top-level 'subject:' map", source));
    }
    f.allowOnly(root, "", {"subject"});
    const YAML::Node node = root["subject"];
    const std::string key = "subject";
    f.allowOnly(node, key, {"mass", "height", "segment_mass_scale", "passive", "reflex"});
    Anthropometry body;
    if (!node["mass"]) f.fail(node, "'subject.mass' (kg) is required");
    if (!node["height"]) f.fail(node, "'subject.height' (m) is required");
    readInRange(f, node, key, "mass", kBodyMassMin, kBodyMassMax, "kg", body.body_mass);
    readInRange(f, node, key, "height", kHeightMin, kHeightMax, "m", body.height);
    SubjectSpec s;
    s.label = source;
    s.body = body;
    readInRange(f, node, key, "segment_mass_scale", 0.5, 1.5, "(a factor)", s.segment_mass_scale);
    if (const YAML::Node passive = node["passive"]) readPassive(f, passive, s);
    if (const YAML::Node reflex = node["reflex"]) readReflex(f, reflex, s);
    return s;
}

SubjectSpec loadSubjectFile(const std::string& path) {
    return parseSubjectFile(loadYamlFile(path), path);
}

SubjectSpec parseSubjectOrFile(const std::string& text) {
    if (endsWith(text, ".yaml") || endsWith(text, ".yml")) return loadSubjectFile(text);
    return parseSubject(text);
}

}  // namespace exo
