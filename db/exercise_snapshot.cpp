#include "db/exercise_snapshot.h"

#include <yaml-cpp/yaml.h>

#include "core/config/exercise_file.h"

namespace exo::db {

std::string exerciseSnapshotYaml(const ExerciseRecord& r) {
    const Exercise& e = r.exercise;
    YAML::Emitter out;
    out.SetDoublePrecision(17);
    out << YAML::BeginMap << YAML::Key << "exercise" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << e.name;
    out << YAML::Key << "duration" << YAML::Value << e.duration;
    if (e.start_position) {
        out << YAML::Key << "start_position" << YAML::Value << YAML::Flow << YAML::BeginSeq
            << (*e.start_position)[0] << (*e.start_position)[1] << YAML::EndSeq;
    }
    for (int j = 0; j < kJoints; ++j) {
        const JointSinusoid& s = e.joints[j];
        out << YAML::Key << kJointNames[j] << YAML::Value << YAML::Flow << YAML::BeginMap;
        out << YAML::Key << "A" << YAML::Value << s.A << YAML::Key << "B" << YAML::Value << s.B;
        out << YAML::Key << "omega" << YAML::Value << s.omega << YAML::Key << "phi" << YAML::Value
            << s.phi << YAML::EndMap;
    }
    out << YAML::EndMap;
    out << YAML::Key << "ramp_in" << YAML::Value << r.ramp_in_s;
    out << YAML::Key << "notes" << YAML::Value << r.notes;
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

ExerciseRecord exerciseFromSnapshotYaml(const std::string& text) {
    const YAML::Node root = YAML::Load(text);
    YAML::Node file;
    file["exercise"] = root["exercise"];
    ExerciseRecord r;
    r.exercise = parseExercise(file, "session exercise snapshot");
    r.ramp_in_s = root["ramp_in"] ? root["ramp_in"].as<double>() : r.exercise.ramp_in;
    r.exercise.ramp_in = r.ramp_in_s;
    if (root["notes"]) r.notes = root["notes"].as<std::string>();
    return r;
}

}  // namespace exo::db
