#include "services/impedance/recorded_run.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace exo::services {
namespace {

std::optional<AssessmentOptions> assessmentOptions(const YAML::Node& snapshot) {
    const YAML::Node a = snapshot["assessment"];
    if (!a || !a.IsMap()) return std::nullopt;
    AssessmentOptions o;
    o.slow_velocity = a["slow_velocity"].as<double>(o.slow_velocity);
    o.fast_velocity = a["fast_velocity"].as<double>(o.fast_velocity);
    o.hold_s = a["hold_s"].as<double>(o.hold_s);
    o.repeats = a["repeats"].as<int>(o.repeats);
    o.margin = a["margin"].as<double>(o.margin);
    if (const YAML::Node t = a["end_feel_torque"]; t && t.IsSequence() && t.size() == kJoints) {
        for (std::size_t j = 0; j < kJoints; ++j) o.end_feel_torque[j] = t[j].as<double>();
    }
    return o;
}

}  // namespace

ResolvedRun recordedRun(const db::SessionRecord& session, const db::Subject& subject) {
    YAML::Node snapshot;
    try {
        snapshot = YAML::Load(session.config_snapshot);
    } catch (const YAML::Exception& e) {
        throw std::invalid_argument(fmt::format(
            "session {}: its config snapshot cannot be read: {}", session.id, e.what()));
    }
    // The config as the session read it: its text, not the file as it is now.
    const YAML::Node config = snapshot["config"];
    ConfigFile file =
        config && config.IsScalar() && YAML::Load(config.Scalar()).IsMap()
            ? configFromText(config.Scalar(), fmt::format("session {}'s config", session.id))
            : readConfigFile("");
    RunRequest request;
    request.subject = fmt::format("{}:{}", subject.body_mass_kg, subject.height_m);
    if (const YAML::Node body = snapshot["subject_body"];
        body && body.IsSequence() && body.size() == 2)
        request.subject = fmt::format("{}:{}", body[0].as<double>(), body[1].as<double>());
    if (const YAML::Node rom = snapshot["range_of_motion"];
        rom && rom.IsSequence() && rom.size() == kJoints) {
        for (std::size_t j = 0; j < kJoints; ++j)
            request.range_of_motion[j] = JointRange{rom[j][0].as<double>(), rom[j][1].as<double>()};
    }
    ResolvedRun run;
    if (session.kind == db::SessionKind::Assessment) {
        // The protocol again, from the options and range it ran with: its segments tell the
        // estimate each joint's stretches.
        const auto options = assessmentOptions(snapshot);
        request.assessment = options.value_or(AssessmentOptions{});
        run = resolveRun(request);
        // The end-feel torque it ran with (resolveRun took the built-in config's).
        run.assessment->end_feel_torque = options && snapshot["assessment"]["end_feel_torque"]
                                              ? options->end_feel_torque
                                              : file.run.end_feel_torque;
    } else {
        run.subject = parseSubject(request.subject);
        run.plant.kind = PlantKind::Exo;
        run.range_of_motion = file.run.plant.limits;
        for (int j = 0; j < kJoints; ++j) {
            if (const auto& r = request.range_of_motion[static_cast<std::size_t>(j)]) {
                run.range_of_motion[static_cast<std::size_t>(j)].position_min = r->min;
                run.range_of_motion[static_cast<std::size_t>(j)].position_max = r->max;
            }
        }
    }
    run.config_file = std::move(file);
    run.config = run.config_file.run;
    run.config.controller_kind = session.controller_kind;
    run.subject.label = subject.code;
    run.plant.params = run.config.plant;
    run.plant.subject = run.subject;
    return run;
}

}  // namespace exo::services
