// configSnapshot (session_service.h): what a recorded session ran with.
#include <yaml-cpp/yaml.h>

#include "services/session/session_service.h"

namespace exo::services {
std::string configSnapshot(const ResolvedRun& run, const SessionOptions& o) {
    const ConfigFile& file = run.config_file;
    YAML::Emitter out;
    out << YAML::BeginMap;
    out << YAML::Key << "controller_kind" << YAML::Value << run.config.controller_kind;
    out << YAML::Key << "backend" << YAML::Value << o.backend;
    out << YAML::Key << "realtime" << YAML::Value << o.realtime;
    out << YAML::Key << "period" << YAML::Value << run.config.period;
    // With the period, what the exercise's clock of the stored log is derived from
    // (core/metrics/exercise_clock_replay.h).
    out << YAML::Key << "pause_ramp_time" << YAML::Value << run.config_file.session.pause_ramp_time;
    out << YAML::Key << "duration" << YAML::Value << run.duration;
    out << YAML::Key << "seed" << YAML::Value << run.seed;
    out << YAML::Key << "velocity_noise" << YAML::Value
        << run.config.plant.sensor.velocity_noise_sigma;
    if (run.subject.body) {
        out << YAML::Key << "subject_body" << YAML::Value << YAML::Flow << YAML::BeginSeq
            << run.subject.body->body_mass << run.subject.body->height << YAML::EndSeq;
    }
    out << YAML::Key << "range_of_motion" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& l : run.range_of_motion) {
        out << YAML::Flow << YAML::BeginSeq << l.position_min << l.position_max << YAML::EndSeq;
    }
    out << YAML::EndSeq;
    out << YAML::Key << "injections" << YAML::Value << YAML::Flow << o.injections;
    if (run.assessment) {  // what rebuilds the protocol's segments for the estimate
        const AssessmentOptions& a = *run.assessment;
        out << YAML::Key << "assessment" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
            << "slow_velocity" << YAML::Value << a.slow_velocity << YAML::Key << "fast_velocity"
            << YAML::Value << a.fast_velocity << YAML::Key << "hold_s" << YAML::Value << a.hold_s
            << YAML::Key << "repeats" << YAML::Value << a.repeats << YAML::Key << "margin"
            << YAML::Value << a.margin << YAML::Key << "end_feel_torque" << YAML::Value
            << YAML::Flow << YAML::BeginSeq << a.end_feel_torque[0] << a.end_feel_torque[1]
            << YAML::EndSeq << YAML::EndMap;
    }
    // The text the run was configured from, as read (not read again here).
    out << YAML::Key << "config_file" << YAML::Value << file.path;
    out << YAML::Key << "config" << YAML::Value;
    if (file.built_in && file.text.empty()) {
        out << "(built-in defaults: their file config/default.yaml could not be found)";
    } else {
        out << YAML::Literal << file.text;
    }
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

}  // namespace exo::services
