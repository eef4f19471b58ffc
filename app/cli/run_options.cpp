#include "app/cli/run_options.h"

#include <stdexcept>

#include <fmt/format.h>

#include "app/cli/weights_file.h"
#include "services/session/resource_paths.h"

namespace exo::cli {

services::SessionOptions RunOptions::session(const std::string& command, bool realtime) const {
    services::SessionOptions s;
    s.command = command;
    s.backend = backend;
    s.drives_path = drives_path;
    s.can_log_path = can_log_path;
    s.realtime = realtime;
    s.injections = injections;
    s.csv_path = csv_path;
    commissioning.applyTo(s);
    return s;
}

void RunOptions::Commissioning::applyTo(services::SessionOptions& s) const {
    s.home = home;
    if (!power_on_posture.empty()) {
        if (s.backend != "can-emulated") {
            throw std::invalid_argument(
                "--power-on-posture: only the emulated drives (--backend can-emulated) power up "
                "where they are told; a real arm is where it is");
        }
        s.power_on_posture = Vec2(power_on_posture[0], power_on_posture[1]);
    }
    if (home && s.backend == "sim") {
        throw std::invalid_argument(
            "--home: the simulator needs no homing (its angles are absolute); it homes the CAN "
            "drives: --backend can-emulated or can:IFACE");
    }
}

std::string configOptionHelp() {
    const std::string defaults = services::resourceFile("config/default.yaml").string();
    return fmt::format(
        "FILE.yaml with controller, plant, session and safety parameters; keys not "
        "given keep their defaults (built in, as listed in {})",
        defaults.empty() ? "share/exorehab/config/default.yaml" : defaults);
}

void addExerciseOptions(CLI::App& cmd, services::RunRequest& r) {
    cmd.add_option("--exercise", r.exercise, "paper (the protocol of seed 000) or FILE.yaml")
        ->capture_default_str();
    cmd.add_option("--config", r.config_path, configOptionHelp());
}

void addApproachOption(CLI::App& cmd, std::optional<bool>& approach) {
    cmd.add_option_function<std::string>(
           "--approach", [&approach](const std::string& v) { approach = v == "on"; },
           "on: start from the arm's posture, moving to the exercise's start along a quintic "
           "(session.approach_speed); off: seed 000's step start, as the paper measures it "
           "(default: the config's session.approach, on)")
        ->check(CLI::IsMember({"on", "off"}));
}

void addSimulationOptions(CLI::App& cmd, RunOptions& o) {
    services::RunRequest& r = o.request;
    cmd.add_option("--subject", r.subject, "exo, s1, s2 or MASS:HEIGHT (kg:m)")
        ->capture_default_str();
    addExerciseOptions(cmd, r);
    addApproachOption(cmd, r.approach);
    cmd.add_option("--duration", r.duration, "seconds to run (default: the exercise's)")
        ->check(CLI::PositiveNumber);
    cmd.add_option("--seed", r.seed, "seed of the measurement noise")->capture_default_str();
    cmd.add_option("--velocity-noise", r.velocity_noise,
                   "SIGMA, rad/s: Gaussian noise on the measured velocity")
        ->check(CLI::NonNegativeNumber);
    cmd.add_option("--weights-in", o.weights_in, "start from the learned state in FILE");
    cmd.add_option("--weights-out", o.weights_out, "save the learned state to FILE at the end");
    cmd.add_option("--csv", o.csv_path, "write one row per control step to FILE");
    cmd.add_option("--json", o.json_path, "write the run's summary to FILE");
}

void addPlantOptions(CLI::App& cmd, services::RunRequest& r) {
    cmd.add_option("--controller", r.controller,
                   "nn-itsm|berghuis|berghuis-known|slotine-li|pd (default: the config's "
                   "controller.kind)");
    cmd.add_option("--plant", r.plant,
                   "exo (the exoskeleton + subject) or payload-arm (the horizontal arm of "
                   "seed 001)")
        ->capture_default_str();
    cmd.add_option("--trajectory", r.trajectory,
                   "line (the payload arm's straight line, 1.5 s, then hold) or exercise "
                   "(default: line on payload-arm, exercise on exo)");
    cmd.add_option("--payload", r.payload, "KG carried by the payload arm (default 2)")
        ->check(CLI::NonNegativeNumber);
    cmd.add_option("--drift-from", r.drift_from,
                   "S: parameter drift rates from this time on (default: 1.5 on the line, 10 "
                   "on an exercise)")
        ->check(CLI::NonNegativeNumber);
}

void addRangeOfMotionOptions(CLI::App& cmd, services::RunRequest& r) {
    for (int j = 0; j < kJoints; ++j) {
        auto& range = r.range_of_motion[static_cast<size_t>(j)];
        cmd.add_option_function<std::vector<double>>(
               fmt::format("--rom-{}", kJointNames[j]),
               [&range](const std::vector<double>& v) {
                   range = services::JointRange{v[0], v[1]};
               },
               fmt::format("MIN MAX, rad (as `subject add` takes them): the {} range the therapist "
                           "allows, inside the device's; the safety supervisor holds the session "
                           "to it (default: the device's range)",
                           kJointNames[j]))
            ->expected(2);
    }
}

void addBackendOptions(CLI::App& cmd, RunOptions& o) {
    cmd.add_option("--backend", o.backend,
                   "sim (the simulator), can-emulated (CANopen over an in-process bus to two "
                   "emulated EPOS2 drives) or can:IFACE (SocketCAN, e.g. can:can0; paced "
                   "`run --realtime` only)")
        ->capture_default_str();
    cmd.add_option("--can-log", o.can_log_path,
                   "CAN backends: write every frame sent and received to FILE (candump -l "
                   "format)");
    cmd.add_option("--drives", o.drives_path,
                   "CAN backends: FILE.yaml with node ids and joint <-> motor units (default: "
                   "those of the plant; see resources/config/drives.yaml)");
    cmd.add_option("--inject", o.injections,
                   "NAME@SECONDS: estop, nan, or a backend fault (can-emulated: heartbeat-loss, "
                   "emcy-overcurrent, power-cycle, ...); repeatable");
    addCommissioningOptions(cmd, o.commissioning);
}

void addCommissioningOptions(CLI::App& cmd, RunOptions::Commissioning& o) {
    cmd.add_flag("--home", o.home,
                 "CAN backends: commission the drives first, in the same process (the motor "
                 "check, homing, the direction against gravity, the move to the rest posture), "
                 "as `device home` does; the emulated bench has nobody in it until then");
    cmd.add_option("--power-on-posture", o.power_on_posture,
                   "can-emulated: SHOULDER ELBOW, rad: where the emulated arm is when its drives "
                   "power up (default the paper's rest posture 0 0.785)")
        ->expected(2);
}

void loadWeightsFile(Controller& controller, const std::string& path) {
    if (path.empty()) return;
    try {
        controller.loadLearnedState(readBinaryFile(path));
    } catch (const std::exception& e) {
        throw std::runtime_error(fmt::format("--weights-in {}: {}", path, e.what()));
    }
}

}  // namespace exo::cli
