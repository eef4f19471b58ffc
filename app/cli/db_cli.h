#pragma once
// What the database commands share: the --db option and opening the file, and who acts.
// Once the file has an account, every command that reads or changes data names its user
// with --user NAME; the password comes from the terminal (without echo) or, for scripts,
// from the file descriptor given by --password-fd N (one line). Never as an argument. A
// file without an account needs neither (its actions name the "before accounts" user).
#include <string>

#include <CLI/CLI.hpp>

#include "db/database.h"
#include "services/accounts/actor.h"

namespace exo::cli {

// Adds --db FILE, and --user NAME (`user_option` names it where --user means something
// else) and --password-fd N.
void addDbOption(CLI::App& cmd, std::string& path, const char* user_option = "--user");
// Only --user NAME (or `user_option`) and --password-fd N: for a command that names its
// database otherwise (`db copy --to URI`).
void addLoginOptions(CLI::App& cmd, const char* user_option = "--user");
// The file at `path` (default: the application-data file); says on stderr when
// sessions a crash left running were marked interrupted. Logs the user in when the file has
// accounts; throws std::runtime_error with the reason when that fails.
db::Database openDatabase(const std::string& path);

struct OpenedDatabase {
    db::Database database;
    accounts::Actor actor;  // who logged in (or the "before accounts" user)
};
OpenedDatabase openDatabaseAs(const std::string& path);
// Opens the file without logging in (the first administrator's `user add`, `audit verify`
// before its login row is written).
db::Database openDatabaseOnly(const std::string& path);
// Logs in the --user of this command on `database` (as openDatabaseAs does).
accounts::Actor authenticate(db::Database& database);

}  // namespace exo::cli
