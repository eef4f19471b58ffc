#include "app/cli/db_cli.h"

#include <cstdio>
#include <stdexcept>

#include <fmt/format.h>

#include "app/cli/password_input.h"
#include "services/accounts/account_service.h"

namespace exo::cli {
namespace {

// Who this command acts as. One command runs per process, so every command's --user and
// --password-fd bind to these.
struct Login {
    std::string user;
    std::string user_option = "--user";
    int password_fd = -1;
};

Login& login() {
    static Login l;
    return l;
}

}  // namespace

void addDbOption(CLI::App& cmd, std::string& path, const char* user_option) {
    cmd.add_option("--db", path,
                   "FILE or URI: the ExoRehab database, a file (default: $XDG_DATA_HOME or "
                   "~/.local/share, /exorehab/exorehab.sqlite; created on first use) or a "
                   "PostgreSQL server's postgresql://[user@]host[:port]/database (its password "
                   "from ~/.pgpass or PGSERVICEFILE, never in the URI)");
    addLoginOptions(cmd, user_option);
}

void addLoginOptions(CLI::App& cmd, const char* user_option) {
    cmd.add_option(user_option, login().user,
                   "NAME: who acts (needed once the database has an account)");
    cmd.add_option("--password-fd", login().password_fd,
                   "N: read the password from file descriptor N (one line) instead of the "
                   "terminal");
    cmd.preparse_callback([user_option](std::size_t) { login().user_option = user_option; });
}

db::Database openDatabaseOnly(const std::string& path) {
    db::Database database(path.empty() ? db::defaultDatabasePath() : path);
    if (const int n = database.openReport().sessions_interrupted; n > 0) {
        fmt::print(stderr,
                   "note: {} session{} left running by a crash {} now interrupted "
                   "(their log is kept)\n",
                   n, n == 1 ? "" : "s", n == 1 ? "is" : "are");
    }
    return database;
}

accounts::Actor authenticate(db::Database& database) {
    accounts::AccountService accounts(database.connection());
    const Login& l = login();
    if (!accounts.hasAccounts()) {
        if (!l.user.empty()) {
            throw std::runtime_error(fmt::format(
                "{} {}: the database {} has no account yet; add the first administrator with "
                "`exorehab-cli user add --role admin`, or leave out {}",
                l.user_option, l.user, database.path(), l.user_option));
        }
        return accounts::beforeAccountsActor();
    }
    if (l.user.empty()) {
        throw std::runtime_error(
            fmt::format("the database {} has accounts: give {} NAME (the password is asked on the "
                        "terminal, or read from --password-fd N)",
                        database.path(), l.user_option));
    }
    const std::string password =
        readPassword(l.password_fd, fmt::format("password for {}: ", l.user), "--password-fd");
    const accounts::LoginResult result = accounts.login(l.user, password, "cli");
    if (!result.ok()) throw std::runtime_error(result.message);
    return *result.actor;
}

OpenedDatabase openDatabaseAs(const std::string& path) {
    db::Database database = openDatabaseOnly(path);
    accounts::Actor actor = authenticate(database);
    return OpenedDatabase{std::move(database), std::move(actor)};
}

db::Database openDatabase(const std::string& path) {
    return std::move(openDatabaseAs(path).database);
}

}  // namespace exo::cli
