// `db init`: create, migrate and check the database file.
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "db/statement.h"

namespace exo::cli {
namespace {

void runDbInit(const std::string& path) {
    db::Database database = openDatabase(path);
    const auto& report = database.openReport();
    const std::string what = report.version_before == 0 ? "created"
                             : report.version_before == report.version_after
                                 ? "up to date"
                                 : fmt::format("migrated from version {}", report.version_before);
    fmt::print("{}: schema version {} ({})\n", database.path(), report.version_after, what);
    db::Statement check = database.connection().prepare("PRAGMA integrity_check");
    std::string problems;
    while (check.step()) {
        if (check.getText(0) != "ok") problems += "\n  " + check.getText(0);
    }
    if (!problems.empty()) {
        throw std::runtime_error(
            fmt::format("{}: integrity check failed:{}", database.path(), problems));
    }
    fmt::print("integrity check: ok\n");
}

}  // namespace

void addDbCommand(CLI::App& app) {
    CLI::App* db = app.add_subcommand("db", "the database file");
    db->require_subcommand(1);
    auto path = std::make_shared<std::string>();
    CLI::App* init = db->add_subcommand(
        "init", "create the file (or bring it to this build's schema) and check its integrity");
    addDbOption(*init, *path);
    init->callback([path] { runDbInit(*path); });
}

}  // namespace exo::cli
