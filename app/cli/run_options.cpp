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

ResolvedRun resolveRun(const RunOptions& o) {
    ResolvedRun run;
    if (!o.config_path.empty()) run.config = loadRunConfig(o.config_path);
    if (o.velocity_noise) run.config.plant.sensor.velocity_noise_sigma = *o.velocity_noise;
    run.config.plant.validate();
    run.subject = parseSubject(o.subject);
    run.exercise = o.exercise == "paper" ? paperProtocol() : loadExerciseFile(o.exercise);
    validateExercise(run.exercise, run.config.plant.limits);
    run.duration = o.duration ? *o.duration : run.exercise.duration;
    return run;
}

}  // namespace exo::cli
