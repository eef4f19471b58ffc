#pragma once
// One simulated run as `simulate` and `demo` do it.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/run_options.h"
#include "core/control/controller.h"
#include "core/metrics/tracking_metrics.h"

namespace exo::cli {

struct SimulationResult {
    TrackingSummary summary;
    double wall_time_s = 0.0;
    double delta = 0.0;
    Vec2 torque_limits = Vec2::Zero();
    std::vector<double> parameter_drift;  // per parameter, per s, from run.drift_from on
    std::vector<double> final_parameters;
};

// Runs `run` with `controller` (its learned state as given); writes the CSV when
// csv_path is not empty.
SimulationResult simulateRun(const ResolvedRun& run, Controller& controller, std::uint64_t seed,
                             const std::string& csv_path);

}  // namespace exo::cli
