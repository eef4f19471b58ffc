#pragma once
// Options shared by the commands that run a controller: subject, exercise, config.
#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/config/run_config.h"
#include "core/exercise/exercise.h"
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
};

void addExerciseOptions(CLI::App& cmd, RunOptions& o);
void addSimulationOptions(CLI::App& cmd, RunOptions& o);

// What the options resolve to, validated: throws std::invalid_argument or ConfigError.
struct ResolvedRun {
    RunConfig config;
    SubjectSpec subject;
    Exercise exercise;
    double duration = 0.0;
};

ResolvedRun resolveRun(const RunOptions& o);

}  // namespace exo::cli
