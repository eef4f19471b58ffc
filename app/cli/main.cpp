// exorehab-cli: the headless face of ExoRehab (simulation, replay, demo).
#include <cstdio>
#include <exception>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "app/cli/commands.h"
#include "app/version/version_text.h"

int main(int argc, char** argv) {
    CLI::App app{"ExoRehab: passive-motion rehabilitation on a 2-DOF upper-limb exoskeleton"};
    app.require_subcommand(1);
    app.set_version_flag("--version", exo::build::versionLine("exorehab-cli"));
    exo::cli::addSimulateCommand(app);
    exo::cli::addReplayCommand(app);
    exo::cli::addDemoCommand(app);
    exo::cli::addCheckGainsCommand(app);
    exo::cli::addRunCommand(app);
    exo::cli::addTimingBaselineCommand(app);
    exo::cli::addDriveEmulatorCommand(app);
    exo::cli::addDbCommand(app);
    exo::cli::addSubjectCommand(app);
    exo::cli::addExerciseCommand(app);
    exo::cli::addSessionCommand(app);
    exo::cli::addReportCommand(app);
    exo::cli::addUserCommand(app);
    exo::cli::addAuditCommand(app);
    exo::cli::addDeviceCommand(app);
    exo::cli::addAssessCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const std::exception& e) {
        fmt::print(stderr, "exorehab-cli: error: {}\n", e.what());
        return 1;
    }
    return 0;
}
