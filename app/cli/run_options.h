#pragma once
// The options of the commands that run a controller (`simulate`, `run`, `replay`,
// `demo`): what to run (services::RunRequest), where the hardware is, what to write.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/control/controller.h"
#include "services/session/run_request.h"
#include "services/session/session_service.h"

namespace exo::cli {

struct RunOptions {
    services::RunRequest request;
    std::string weights_in;
    std::string weights_out;
    std::string csv_path;
    std::string json_path;
    // The hardware behind the session (`simulate` and `run`).
    std::string backend = "sim";
    std::string can_log_path;
    std::string drives_path;
    std::vector<std::string> injections;
    struct Commissioning {
        bool home = false;                     // --home: commission the CAN drives first
        std::vector<double> power_on_posture;  // --power-on-posture SHOULDER ELBOW (emulated)
        // Into `session`, whose backend must be set; throws naming the option when it does not
        // fit the backend.
        void applyTo(services::SessionOptions& session) const;
    } commissioning;

    services::SessionOptions session(const std::string& command, bool realtime) const;
};

// --config's help: what the defaults are and where their file is installed.
std::string configOptionHelp();
// --exercise, --config.
void addExerciseOptions(CLI::App& cmd, services::RunRequest& request);
// --approach on|off into `approach` (unset: the config's session.approach, on by default).
void addApproachOption(CLI::App& cmd, std::optional<bool>& approach);
// --subject, --approach, --duration, --seed, --velocity-noise, --weights-in/-out, --csv, --json.
void addSimulationOptions(CLI::App& cmd, RunOptions& o);
// --controller, --plant, --trajectory, --payload, --drift-from.
void addPlantOptions(CLI::App& cmd, services::RunRequest& request);
// --rom-shoulder MIN MAX, --rom-elbow MIN MAX (rad): the subject's range (`simulate`, `run`).
void addRangeOfMotionOptions(CLI::App& cmd, services::RunRequest& request);
// --backend, --can-log, --drives, --inject, --home, --power-on-posture (`simulate` and `run`).
void addBackendOptions(CLI::App& cmd, RunOptions& o);

// --home and --power-on-posture (simulate, run, session run, session assess, assess).
void addCommissioningOptions(CLI::App& cmd, RunOptions::Commissioning& o);

// --weights-in FILE into the controller (a no-op for an empty path); throws naming the file.
void loadWeightsFile(Controller& controller, const std::string& path);

}  // namespace exo::cli
