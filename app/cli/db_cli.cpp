#include "app/cli/db_cli.h"

#include <cstdio>

#include <fmt/format.h>

namespace exo::cli {

void addDbOption(CLI::App& cmd, std::string& path) {
    cmd.add_option("--db", path,
                   "FILE: the ExoRehab database (default: $XDG_DATA_HOME or "
                   "~/.local/share, /exorehab/exorehab.sqlite; created on first use)");
}

db::Database openDatabase(const std::string& path) {
    db::Database database(path.empty() ? db::defaultDatabasePath() : path);
    if (const int n = database.openReport().sessions_interrupted; n > 0) {
        fmt::print(stderr,
                   "note: {} session{} left running by a crash {} now interrupted "
                   "(their log is kept)\n",
                   n, n == 1 ? "" : "s", n == 1 ? "is" : "are");
    }
    return database;
}

}  // namespace exo::cli
