#include "app/cli/run_options.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/config/exercise_file.h"

namespace exo::cli {

void addExerciseOptions(CLI::App& cmd, RunOptions& o) {
    cmd.add_option("--exercise", o.exercise, "paper (the protocol of seed 000) or FILE.yaml")
        ->capture_default_str();
    cmd.add_option("--config", o.config_path,
                   "FILE.yaml with controller and plant parameters (defaults: "
                   "resources/config/default.yaml); keys not given keep their defaults");
}

void addSimulationOptions(CLI::App& cmd, RunOptions& o) {
    cmd.add_option("--subject", o.subject, "exo, s1, s2 or MASS:HEIGHT (kg:m)")
        ->capture_default_str();
    addExerciseOptions(cmd, o);
    cmd.add_option("--duration", o.duration, "seconds to run (default: the exercise's)")
        ->check(CLI::PositiveNumber);
    cmd.add_option("--seed", o.seed, "seed of the measurement noise")->capture_default_str();
    cmd.add_option("--velocity-noise", o.velocity_noise,
                   "SIGMA, rad/s: Gaussian noise on the measured velocity")
        ->check(CLI::NonNegativeNumber);
    cmd.add_option("--weights-in", o.weights_in, "start from the learned state in FILE");
    cmd.add_option("--weights-out", o.weights_out, "save the learned state to FILE at the end");
    cmd.add_option("--csv", o.csv_path, "write one row per control step to FILE");
    cmd.add_option("--json", o.json_path, "write the run's summary to FILE");
}

void addPlantOptions(CLI::App& cmd, RunOptions& o) {
    cmd.add_option("--controller", o.controller,
                   "nn-itsm|berghuis|berghuis-known|slotine-li|pd (default: the config's "
                   "controller.kind)");
    cmd.add_option("--plant", o.plant,
                   "exo (the exoskeleton + subject) or payload-arm (the horizontal arm of "
                   "seed 001)")
        ->capture_default_str();
    cmd.add_option("--trajectory", o.trajectory,
                   "line (the payload arm's straight line, 1.5 s, then hold) or exercise "
                   "(default: line on payload-arm, exercise on exo)");
    cmd.add_option("--payload", o.payload, "KG carried by the payload arm (default 2)")
        ->check(CLI::NonNegativeNumber);
    cmd.add_option("--drift-from", o.drift_from,
                   "S: parameter drift rates from this time on (default: 1.5 on the line, 10 "
                   "on an exercise)")
        ->check(CLI::NonNegativeNumber);
}

namespace {

void resolvePlant(const RunOptions& o, ResolvedRun& run) {
    run.plant.kind = parsePlantKind(o.plant);
    run.plant.params = run.config.plant;
    run.plant.subject = run.subject;
    const bool arm = run.plant.kind == PlantKind::PayloadArm;
    if (o.payload) {
        if (!arm) throw std::invalid_argument("--payload is for --plant payload-arm");
        run.plant.payload_arm.payload = *o.payload;
    }
    run.plant.payload_arm.validate();
    const std::string trajectory = o.trajectory ? *o.trajectory : (arm ? "line" : "exercise");
    if (trajectory != "line" && trajectory != "exercise") {
        throw std::invalid_argument(
            fmt::format("unknown trajectory '{}': expected line or exercise", trajectory));
    }
    if (trajectory == "line" && !arm) {
        throw std::invalid_argument(
            "--trajectory line is the payload arm's (seed 001): add --plant payload-arm");
    }
    run.line_trajectory = trajectory == "line";
    if (run.line_trajectory && !o.duration) run.duration = 6.0;  // the paper's study
    run.drift_from = o.drift_from ? *o.drift_from : (run.line_trajectory ? 1.5 : 10.0);
}

}  // namespace

ResolvedRun resolveRun(const RunOptions& o) {
    ResolvedRun run;
    if (!o.config_path.empty()) run.config = loadRunConfig(o.config_path);
    if (o.velocity_noise) run.config.plant.sensor.velocity_noise_sigma = *o.velocity_noise;
    run.config.plant.validate();
    if (o.controller) {
        requireKnownControllerKind(*o.controller);
        run.config.controller_kind = *o.controller;
    }
    run.subject = parseSubject(o.subject);
    run.exercise = o.exercise == "paper" ? paperProtocol() : loadExerciseFile(o.exercise);
    const bool arm = o.plant == "payload-arm";
    if (!arm) validateExercise(run.exercise, run.config.plant.limits);  // the exo's range
    run.duration = o.duration ? *o.duration : run.exercise.duration;
    resolvePlant(o, run);
    return run;
}

}  // namespace exo::cli
