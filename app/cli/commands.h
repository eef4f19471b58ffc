#pragma once
#include <CLI/CLI.hpp>

namespace exo::cli {

// Each registers its subcommand; the callback runs it and throws on failure.
void addSimulateCommand(CLI::App& app);
void addReplayCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);

}  // namespace exo::cli
