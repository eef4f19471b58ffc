// `user add|list|disable|passwd`: the local accounts.
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "app/cli/password_input.h"
#include "db/utc_time.h"
#include "services/accounts/account_service.h"

namespace exo::cli {
namespace {

struct UserOptions {
    std::string db;
    std::string name;
    std::string role;
    std::string display_name;
    int new_password_fd = -1;
    bool json = false;
};

// The password being set: from --new-password-fd, or typed twice on the terminal.
std::string newPassword(const UserOptions& o) {
    if (o.new_password_fd >= 0) return readPasswordFromFd(o.new_password_fd);
    const std::string prompt = fmt::format("new password for {}: ", o.name);
    const std::string first = readPasswordFromTerminal(prompt, "--new-password-fd");
    if (readPasswordFromTerminal("again: ", "--new-password-fd") != first) {
        throw std::runtime_error("the two passwords differ: nothing was changed");
    }
    return first;
}

void runAdd(const UserOptions& o) {
    db::Database database = openDatabaseOnly(o.db);
    accounts::AccountService service(database.connection());
    const accounts::Role role = accounts::parseRole(o.role);
    if (!service.hasAccounts()) {
        // The first account: nobody to act for it yet, so it must be able to manage the rest.
        if (role != accounts::Role::Admin) {
            throw std::invalid_argument(
                "the first account must be an administrator: give --role admin");
        }
        authenticate(database);  // refuses a --user on a file without accounts
        const accounts::Actor admin =
            service.createFirstAdmin(o.name, o.display_name, newPassword(o));
        fmt::print("first administrator {} added to {}\n", admin.user_name, database.path());
        return;
    }
    const accounts::Actor by = authenticate(database);
    service.require(by, accounts::Permission::ManageAccounts);
    const accounts::Actor added =
        service.addAccount(by, o.name, o.display_name, role, newPassword(o));
    fmt::print("{} {} added to {}\n", accounts::roleTitle(added.role), added.user_name,
               database.path());
}

void runList(const UserOptions& o) {
    OpenedDatabase opened = openDatabaseAs(o.db);
    accounts::AccountService service(opened.database.connection());
    service.require(opened.actor, accounts::Permission::ManageAccounts);
    const auto now = std::chrono::system_clock::now();
    const auto all = service.list();
    if (o.json) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& a : all) {
            j.push_back({{"user_name", a.user_name},
                         {"display_name", a.display_name},
                         {"role", accounts::roleName(a.role)},
                         {"disabled", a.disabled},
                         {"locked_until", a.locked_until && *a.locked_until > now
                                              ? nlohmann::json(db::isoUtc(*a.locked_until))
                                              : nlohmann::json()},
                         {"created_at", a.created_at}});
        }
        fmt::print("{}\n", j.dump(2));
        return;
    }
    fmt::print("{:<20} {:<10} {:<9} {}\n", "user", "role", "state", "display name");
    for (const auto& a : all) {
        const bool locked = a.locked_until && *a.locked_until > now;
        fmt::print("{:<20} {:<10} {:<9} {}\n", a.user_name, accounts::roleName(a.role),
                   a.disabled ? "disabled"
                   : locked   ? "locked"
                              : "active",
                   a.display_name);
    }
}

void runDisable(const UserOptions& o) {
    OpenedDatabase opened = openDatabaseAs(o.db);
    accounts::AccountService(opened.database.connection()).disable(opened.actor, o.name);
    fmt::print("account {} disabled\n", o.name);
}

void runPasswd(const UserOptions& o) {
    OpenedDatabase opened = openDatabaseAs(o.db);
    accounts::AccountService service(opened.database.connection());
    if (opened.actor.user_name != o.name)
        service.require(opened.actor, accounts::Permission::ManageAccounts);
    service.changePassword(opened.actor, o.name, newPassword(o));
    fmt::print("password of {} changed\n", o.name);
}

}  // namespace

void addUserCommand(CLI::App& app) {
    auto o = std::make_shared<UserOptions>();
    CLI::App* user = app.add_subcommand("user", "local accounts (administrators manage them)");
    user->require_subcommand(1);
    const auto newPasswordOption = [o](CLI::App* cmd) {
        cmd->add_option("--new-password-fd", o->new_password_fd,
                        "N: read the new password from file descriptor N (one line); "
                        "default: asked twice on the terminal");
    };

    CLI::App* add = user->add_subcommand(
        "add", "add an account (the first, an administrator, on a database without one)");
    addDbOption(*add, o->db);
    add->add_option("--name", o->name, "NAME: the user name (letters, digits, . - _)")->required();
    add->add_option("--role", o->role, "admin or therapist")
        ->required()
        ->check(CLI::IsMember({"admin", "therapist"}));
    add->add_option("--display-name", o->display_name, "TEXT: the name shown (default: NAME)");
    newPasswordOption(add);
    add->callback([o] { runAdd(*o); });

    CLI::App* list = user->add_subcommand("list", "list the accounts");
    addDbOption(*list, o->db);
    list->add_flag("--json", o->json, "as JSON");
    list->callback([o] { runList(*o); });

    CLI::App* disable = user->add_subcommand("disable",
                                             "disable an account (it stays, named "
                                             "in the audit trail)");
    addDbOption(*disable, o->db);
    disable->add_option("--name", o->name, "NAME")->required();
    disable->callback([o] { runDisable(*o); });

    CLI::App* passwd =
        user->add_subcommand("passwd", "set a password (one's own; another's: an administrator)");
    addDbOption(*passwd, o->db);
    passwd->add_option("--name", o->name, "NAME")->required();
    newPasswordOption(passwd);
    passwd->callback([o] { runPasswd(*o); });
}

}  // namespace exo::cli
