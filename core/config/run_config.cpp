#include "core/config/run_config.h"

#include <cmath>

#include <fmt/format.h>

#include "core/config/yaml_fields.h"

namespace exo {
namespace {

void readEstimate(const YAML::Node& node, const std::string& key, const char* name,
                  const YamlFields& f, ModelEstimate& out) {
    std::string text = modelEstimateName(out);
    f.read(node, key, name, text);
    try {
        out = parseModelEstimate(text);
    } catch (const std::invalid_argument& e) {
        f.fail(node[name], fmt::format("{}.{}: {}", key, name, e.what()));
    }
}

void applyBerghuis(const YAML::Node& node, const std::string& key, bool adaptive,
                   const YamlFields& f, BerghuisParams& p) {
    if (adaptive) {
        f.allowOnly(node, key, {"kp", "kd", "lambda0", "gamma", "initial_estimate"});
        f.read(node, key, "gamma", p.gamma);
        readEstimate(node, key, "initial_estimate", f, p.initial_estimate);
    } else {
        f.allowOnly(node, key, {"kp", "kd", "lambda0"});
    }
    f.read(node, key, "kp", p.kp);
    f.read(node, key, "kd", p.kd);
    f.read(node, key, "lambda0", p.lambda0);
}

void applySeed001Controllers(const YAML::Node& node, const YamlFields& f, RunConfig& config) {
    if (const auto n = node["berghuis"]) {
        applyBerghuis(n, "controller.berghuis", true, f, config.berghuis);
    }
    if (const auto n = node["berghuis-known"]) {
        applyBerghuis(n, "controller.berghuis-known", false, f, config.berghuis_known);
    }
    if (const auto n = node["slotine-li"]) {
        const std::string k = "controller.slotine-li";
        f.allowOnly(n, k, {"kd", "lambda0", "gamma", "initial_estimate"});
        auto& p = config.slotine_li;
        f.read(n, k, "kd", p.kd);
        f.read(n, k, "lambda0", p.lambda0);
        f.read(n, k, "gamma", p.gamma);
        readEstimate(n, k, "initial_estimate", f, p.initial_estimate);
    }
    if (const auto n = node["pd"]) {
        const std::string k = "controller.pd";
        f.allowOnly(n, k, {"kp", "kd", "gravity_model"});
        f.read(n, k, "kp", config.pd.kp);
        f.read(n, k, "kd", config.pd.kd);
        readEstimate(n, k, "gravity_model", f, config.pd.gravity_model);
    }
    if (const auto n = node["assessment-pd"]) {
        const std::string k = "controller.assessment-pd";
        f.allowOnly(n, k, {"kp", "kd"});
        f.read(n, k, "kp", config.assessment_pd.kp);
        f.read(n, k, "kd", config.assessment_pd.kd);
    }
}

void applyController(const YAML::Node& node, const YamlFields& f, RunConfig& config) {
    const std::string key = "controller";
    // The NN-ITSM keys sit directly under "controller"; the others in their kind's section.
    f.allowOnly(node, key,
                {"kind", "dt", "alpha", "beta", "gamma1", "gamma2", "delta", "K", "gamma_theta",
                 "hidden", "learning_rate", "freeze_below_delta", "berghuis", "berghuis-known",
                 "slotine-li", "pd", "assessment-pd"});
    f.read(node, key, "kind", config.controller_kind);
    try {
        requireKnownControllerKind(config.controller_kind);
    } catch (const std::invalid_argument& e) {
        f.fail(node["kind"], e.what());
    }
    applySeed001Controllers(node, f, config);
    auto& p = config.nn_itsm;
    f.read(node, key, "alpha", p.alpha);
    f.read(node, key, "beta", p.beta);
    f.read(node, key, "gamma1", p.gamma1);
    f.read(node, key, "gamma2", p.gamma2);
    f.read(node, key, "delta", p.delta);
    f.read(node, key, "K", p.K);
    f.read(node, key, "gamma_theta", p.gamma_theta);
    f.read(node, key, "freeze_below_delta", p.freeze_below_delta);
    if (const auto hidden = node["hidden"]) {
        f.allowOnly(hidden, "controller.hidden", {"M", "C", "G", "D"});
        f.read(hidden, "controller.hidden", "M", p.hidden.M);
        f.read(hidden, "controller.hidden", "C", p.hidden.C);
        f.read(hidden, "controller.hidden", "G", p.hidden.G);
        f.read(hidden, "controller.hidden", "D", p.hidden.D);
    }
    if (const auto lr = node["learning_rate"]) {
        const std::string k = "controller.learning_rate";
        f.allowOnly(lr, k, {"M1", "M2", "C1", "C2", "G1", "G2", "D1", "D2"});
        auto& r = p.learning_rate;
        f.read(lr, k, "M1", r.M1);
        f.read(lr, k, "M2", r.M2);
        f.read(lr, k, "C1", r.C1);
        f.read(lr, k, "C2", r.C2);
        f.read(lr, k, "G1", r.G1);
        f.read(lr, k, "G2", r.G2);
        f.read(lr, k, "D1", r.D1);
        f.read(lr, k, "D2", r.D2);
    }
}

void applyJoint(const YAML::Node& node, const std::string& key, const YamlFields& f,
                PlantParams& plant, int j) {
    f.allowOnly(node, key, {"link", "actuator", "friction", "passive", "limits", "stop"});
    if (const auto n = node["link"]) {
        const std::string k = key + ".link";
        f.allowOnly(n, k, {"mass", "com", "inertia_com", "length"});
        auto& l = plant.links[j];
        f.read(n, k, "mass", l.mass);
        f.read(n, k, "com", l.com);
        f.read(n, k, "inertia_com", l.inertia_com);
        f.read(n, k, "length", l.length);
    }
    if (const auto n = node["actuator"]) {
        const std::string k = key + ".actuator";
        f.allowOnly(
            n, k,
            {"torque_constant", "gear_ratio", "efficiency", "current_limit", "rotor_inertia"});
        auto& a = plant.actuators[j];
        f.read(n, k, "torque_constant", a.torque_constant);
        f.read(n, k, "gear_ratio", a.gear_ratio);
        f.read(n, k, "efficiency", a.efficiency);
        f.read(n, k, "current_limit", a.current_limit);
        f.read(n, k, "rotor_inertia", a.rotor_inertia);
    }
    if (const auto n = node["friction"]) {
        const std::string k = key + ".friction";
        f.allowOnly(n, k, {"viscous", "coulomb", "smoothing_velocity"});
        auto& fr = plant.friction[j];
        f.read(n, k, "viscous", fr.viscous);
        f.read(n, k, "coulomb", fr.coulomb);
        f.read(n, k, "smoothing_velocity", fr.smoothing_velocity);
    }
    if (const auto n = node["passive"]) {
        const std::string k = key + ".passive";
        f.allowOnly(n, k, {"stiffness", "damping", "rest_angle"});
        auto& p = plant.passive[j];
        f.read(n, k, "stiffness", p.stiffness);
        f.read(n, k, "damping", p.damping);
        f.read(n, k, "rest_angle", p.rest_angle);
    }
    if (const auto n = node["limits"]) {
        const std::string k = key + ".limits";
        f.allowOnly(n, k, {"position_min", "position_max", "velocity_max", "acceleration_max"});
        auto& l = plant.limits[j];
        f.read(n, k, "position_min", l.position_min);
        f.read(n, k, "position_max", l.position_max);
        f.read(n, k, "velocity_max", l.velocity_max);
        f.read(n, k, "acceleration_max", l.acceleration_max);
    }
    if (const auto n = node["stop"]) {
        const std::string k = key + ".stop";
        f.allowOnly(n, k, {"position_min", "position_max", "stiffness", "damping"});
        auto& s = plant.stops[j];
        f.read(n, k, "position_min", s.position_min);
        f.read(n, k, "position_max", s.position_max);
        f.read(n, k, "stiffness", s.stiffness);
        f.read(n, k, "damping", s.damping);
    }
}

void applyPlant(const YAML::Node& node, const YamlFields& f, PlantParams& plant) {
    const std::string key = "plant";
    f.allowOnly(node, key, {"gravity", "substeps", "shoulder", "elbow", "sensor", "disturbance"});
    f.read(node, key, "gravity", plant.gravity);
    f.read(node, key, "substeps", plant.substeps);
    for (int j = 0; j < kJoints; ++j) {
        if (const auto n = node[kJointNames[j]]) {
            applyJoint(n, key + "." + kJointNames[j], f, plant, j);
        }
    }
    if (const auto n = node["sensor"]) {
        const std::string k = "plant.sensor";
        f.allowOnly(
            n, k,
            {"encoder_counts_per_motor_rev", "velocity_filter_cutoff_hz", "velocity_noise_sigma"});
        f.read(n, k, "encoder_counts_per_motor_rev", plant.sensor.encoder_counts_per_motor_rev);
        f.read(n, k, "velocity_filter_cutoff_hz", plant.sensor.velocity_filter_cutoff_hz);
        f.read(n, k, "velocity_noise_sigma", plant.sensor.velocity_noise_sigma);
    }
    if (const auto n = node["disturbance"]) {
        const std::string k = "plant.disturbance";
        f.allowOnly(n, k, {"offset", "amplitude", "frequency_hz", "start_time"});
        f.read(n, k, "offset", plant.disturbance.offset);
        f.read(n, k, "amplitude", plant.disturbance.amplitude);
        f.read(n, k, "frequency_hz", plant.disturbance.frequency_hz);
        f.read(n, k, "start_time", plant.disturbance.start_time);
    }
}

}  // namespace

void requireKnownControllerKind(const std::string& kind) {
    for (const char* known : kControllerKinds) {
        if (kind == known) return;
    }
    throw std::invalid_argument(
        fmt::format("controller.kind '{}' is not known (known: nn-itsm, berghuis, berghuis-known, "
                    "slotine-li, pd, assessment-pd)",
                    kind));
}

void applyRunConfig(const YAML::Node& root, const std::string& source, RunConfig& config) {
    const YamlFields f(source);
    if (!root || root.IsNull()) return;  // an empty file changes nothing
    // "session" and "safety" belong to the session runtime (core/config/session_config.h).
    f.allowOnly(root, "", {"controller", "plant", "assessment", "session", "safety"});
    if (const auto session = root["session"]; session && session.IsMap() && session["period"]) {
        f.read(session, "session", "period", config.period);
        if (!(config.period > 0.0) || config.period > 0.1) {
            f.fail(session["period"],
                   fmt::format("session.period must be in (0, 0.1] s (got {})", config.period));
        }
    }
    if (const auto n = root["controller"]) applyController(n, f, config);
    if (const auto n = root["controller"]; n && n.IsMap() && n["dt"]) {
        // The period is declared once; a controller step of its own would be a second clock.
        double dt = 0.0;
        f.read(n, "controller", "dt", dt);
        if (dt != config.period) {
            f.fail(n["dt"], fmt::format("controller.dt ({} s) differs from session.period ({} s): "
                                        "the control period is set once, in session.period; "
                                        "remove controller.dt",
                                        dt, config.period));
        }
    }
    config.nn_itsm.dt = config.period;
    if (const auto n = root["plant"]) applyPlant(n, f, config.plant);
    if (const auto n = root["assessment"]) {
        f.allowOnly(n, "assessment", {"end_feel_torque"});
        f.read(n, "assessment", "end_feel_torque", config.end_feel_torque);
        for (int j = 0; j < kJoints; ++j) {
            if (!(config.end_feel_torque[j] > 0.0) || !std::isfinite(config.end_feel_torque[j])) {
                f.fail(n["end_feel_torque"],
                       fmt::format("assessment.end_feel_torque must be a positive torque for each "
                                   "joint, N m (got {} for the {})",
                                   config.end_feel_torque[j], kJointNames[j]));
            }
        }
    }
    try {
        config.nn_itsm.validate();
        config.berghuis.validate("berghuis");
        config.berghuis_known.validate("berghuis-known");
        config.slotine_li.validate();
        config.pd.validate();
        config.assessment_pd.validate();
        config.plant.validate();
    } catch (const std::invalid_argument& e) {
        throw ConfigError(fmt::format("{}: {}", source, e.what()));
    }
}

RunConfig loadRunConfig(const std::string& path) {
    RunConfig config;
    applyRunConfig(loadYamlFile(path), path, config);
    return config;
}

}  // namespace exo
