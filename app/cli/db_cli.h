#pragma once
// What the database commands share: the --db option and opening the file.
#include <string>

#include <CLI/CLI.hpp>

#include "db/database.h"

namespace exo::cli {

void addDbOption(CLI::App& cmd, std::string& path);
// The file at `path` (default: the application-data file); says on stderr when
// sessions a crash left running were marked interrupted.
db::Database openDatabase(const std::string& path);

}  // namespace exo::cli
