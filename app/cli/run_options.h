#pragma once
// Options shared by the commands that run a controller: subject, exercise, config.
#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/config/run_config.h"
#include "core/exercise/exercise.h"
#include "core/model/plant_choice.h"
#include "core/model/plant_params.h"

namespace exo::cli {

struct RunOptions {
    std::string subject = "s2";
    std::string exercise = "paper";
    std::string config_path;
    std::optional<double> duration;
    std::uint64_t seed = 1;
    std::optional<double> velocity_noise;
    std::string weights_in;
    std::string weights_out;
    std::string csv_path;
    std::string json_path;
    // simulate only (--backend, --can-log, --drives): the hardware behind the session.
    std::string backend = "sim";
    std::string can_log_path;
    std::string drives_path;
    // simulate only (addPlantOptions): the seed-001 controllers and plants.
    std::optional<std::string> controller;
    std::string plant = "exo";
    std::optional<std::string> trajectory;
    std::optional<double> payload;
    std::optional<double> drift_from;
};

void addExerciseOptions(CLI::App& cmd, RunOptions& o);
void addSimulationOptions(CLI::App& cmd, RunOptions& o);
// --controller, --plant, --trajectory, --payload, --drift-from.
void addPlantOptions(CLI::App& cmd, RunOptions& o);

// What the options resolve to, validated: throws std::invalid_argument or ConfigError.
struct ResolvedRun {
    RunConfig config;
    SubjectSpec subject;
    Exercise exercise;
    double duration = 0.0;
    PlantChoice plant;             // the plant simulated (exo: config.plant + subject)
    bool line_trajectory = false;  // the payload arm's straight line instead of the exercise
    double drift_from = 10.0;      // s: where the parameter drift rate starts
};

ResolvedRun resolveRun(const RunOptions& o);

}  // namespace exo::cli
