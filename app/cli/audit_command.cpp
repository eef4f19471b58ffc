// `audit verify|list`: the audit trail.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "db/audit_log.h"
#include "db/audit_witness.h"
#include "db/station_witness.h"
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
    std::string against;  // a witness file of heads (empty: none)
};

std::string readWitnessFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw std::runtime_error(fmt::format(
            "cannot read the witness file '{}': give a text file of heads (\"audit head: row N, "
            "sha256 HASH\" lines, as the PDF reports print them)",
            path));
    }
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void runVerify(const AuditOptions& o) {
    db::Database database = openDatabaseOnly(o.db);
    // Walked before the login adds its row, so that the result is the file as it was found.
    const db::AuditVerification v = db::audit::verify(database.connection());
    const db::audit::Head head = db::audit::currentHead(database.connection());
    std::optional<db::audit::WitnessCheck> witnesses;
    if (!o.against.empty()) {
        witnesses = db::audit::checkWitnessedHeads(
            database.connection(), db::audit::parseWitnessedHeads(readWitnessFile(o.against)));
    }
    // On a server, this station's own last head too (db/station_witness.h), when it has one.
    const auto own_path = db::stationWitnessPath(database.connection());
    std::optional<db::audit::WitnessCheck> own;
    if (own_path && std::filesystem::exists(*own_path)) {
        own = db::audit::checkWitnessedHeads(
            database.connection(), db::audit::parseWitnessedHeads(readWitnessFile(*own_path)));
    }
    accounts::require(authenticate(database), accounts::Permission::ViewAudit);
    if (!v.ok) {
        throw std::runtime_error(
            fmt::format("the audit trail of {} does not verify: {}", database.path(), v.problem));
    }
    if (own && !own->ok()) {
        throw std::runtime_error(fmt::format(
            "the audit trail of {} holds together but disagrees with the last head this "
            "station wrote ({}): {}; the chain was rewritten after this station saw it",
            database.path(), *own_path, own->disagreements.front()));
    }
    if (witnesses && !witnesses->ok()) {
        std::string lines;
        for (const std::string& d : witnesses->disagreements) lines += "\n  " + d;
        throw std::runtime_error(
            fmt::format("the audit trail of {} holds together but disagrees with {} of the {} "
                        "heads witnessed in {}:{}",
                        database.path(), witnesses->disagreements.size(), witnesses->checked,
                        o.against, lines));
    }
    fmt::print("audit trail of {}: {} rows, the chain and its head hold\n", database.path(),
               v.rows_checked);
    if (witnesses) {
        fmt::print("{} heads witnessed in {}: each is in the chain, with its hash\n",
                   witnesses->checked, o.against);
    }
    if (own) {
        fmt::print("the last head this station wrote ({}) is in the chain, with its hash\n",
                   *own_path);
    }
    fmt::print("{}\n", db::audit::headLine(head));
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
            {"station", r.station ? nlohmann::json(*r.station) : nlohmann::json()},
            {"clock", r.clock},
            {"hash_format", r.hash_format},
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
    verify->add_option("--against", o->against,
                       "FILE: heads witnessed before (lines \"audit head: row N, sha256 HASH\", "
                       "as the PDF reports print them): each must still be in the chain");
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
