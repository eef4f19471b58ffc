// `audit verify|list`: the audit trail.
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "db/audit_log.h"
#include "db/utc_time.h"
#include "services/accounts/permission_denied.h"

namespace exo::cli {
namespace {

struct AuditOptions {
    std::string db;
    std::optional<std::string> subject;
    std::optional<std::string> user;
    std::optional<std::string> since;
    bool json = false;
};

void runVerify(const AuditOptions& o) {
    db::Database database = openDatabaseOnly(o.db);
    // Walked before the login adds its row, so that the result is the file as it was found.
    const db::AuditVerification v = db::audit::verify(database.connection());
    accounts::require(authenticate(database), accounts::Permission::ViewAudit);
    if (!v.ok) {
        throw std::runtime_error(
            fmt::format("the audit trail of {} does not verify: {}", database.path(), v.problem));
    }
    fmt::print("audit trail of {}: {} rows, the chain and its head hold\n", database.path(),
               v.rows_checked);
}

nlohmann::json rowJson(const db::AuditRow& r) {
    return {{"id", r.id},
            {"t_utc", r.t_utc},
            {"user_id", r.user_id ? nlohmann::json(*r.user_id) : nlohmann::json()},
            {"user_name", r.user_name},
            {"action", r.action},
            {"object_type", r.object_type},
            {"object_id", r.object_id},
            {"subject", r.subject_code ? nlohmann::json(*r.subject_code) : nlohmann::json()},
            {"changes", nlohmann::json::parse(r.changes, nullptr, false)},
            {"hash", r.hash}};
}

void runList(const AuditOptions& o) {
    if (o.since) db::checkIsoDateOrTime(*o.since);
    OpenedDatabase opened = openDatabaseAs(o.db);
    accounts::require(opened.actor, accounts::Permission::ViewAudit);
    const auto rows =
        db::audit::list(opened.database.connection(), db::AuditFilter{o.subject, o.user, o.since});
    if (o.json) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& r : rows) j.push_back(rowJson(r));
        fmt::print("{}\n", j.dump(2));
        return;
    }
    fmt::print("{:>5}  {:<24} {:<16} {:<18} {:<14} {}\n", "row", "time (UTC)", "user", "action",
               "object", "changes");
    for (const auto& r : rows) {
        fmt::print("{:>5}  {:<24} {:<16} {:<18} {:<14} {}\n", r.id, r.t_utc, r.user_name, r.action,
                   r.object_type + " " + r.object_id, r.changes);
    }
}

}  // namespace

void addAuditCommand(CLI::App& app) {
    auto o = std::make_shared<AuditOptions>();
    CLI::App* audit = app.add_subcommand("audit", "the audit trail (administrators)");
    audit->require_subcommand(1);

    CLI::App* verify = audit->add_subcommand(
        "verify", "walk the hash chain: exit 0 when it holds, else name the first bad row");
    addDbOption(*verify, o->db);
    verify->callback([o] { runVerify(*o); });

    // --user filters here, so who acts is --as.
    CLI::App* list = audit->add_subcommand("list", "the recorded actions, oldest first");
    addDbOption(*list, o->db, "--as");
    list->add_option("--subject", o->subject, "CODE: actions on this subject");
    list->add_option("--user", o->user, "NAME: actions by this user");
    list->add_option("--since", o->since, "DATE: at or after YYYY-MM-DD[THH:MM:SS[.mmm]Z], UTC");
    list->add_flag("--json", o->json, "as JSON");
    list->callback([o] { runList(*o); });
}

}  // namespace exo::cli
