// `db init`: create, migrate and check the database file. `db import-rescue`: bring back a
// session kept in a rescue file when its database file was removed or replaced. `db compact`:
// rewrite the log's chunks of older layouts in the current one. `db backup`: a consistent copy
// of the live file, checked.
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "app/cli/rescue_lines.h"
#include "core/model/plant_params.h"
#include "db/database_backup.h"
#include "db/database_copy.h"
#include "db/database_location.h"
#include "db/integrity_check.h"
#include "db/rescue_file.h"
#include "db/rescue_import.h"
#include "db/statement.h"
#include "db/telemetry_chunk_codec.h"
#include "db/telemetry_compaction.h"
#include "services/accounts/permission_denied.h"
#include "services/records/pending_rescues.h"
#include "services/records/session_records.h"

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
    if (database.connection().isServer()) {
        // The server keeps its own pages; SQLite's integrity_check has no counterpart there.
        fmt::print("integrity check: the server's own (a server database)\n");
        return;
    }
    std::string problems;
    for (const std::string& p : db::integrityProblems(database.connection()))
        problems += "\n  " + p;
    if (!problems.empty()) {
        throw std::runtime_error(
            fmt::format("{}: integrity check failed:{}", database.path(), problems));
    }
    fmt::print("integrity check: ok\n");
}

void runImportRescue(const std::string& rescue_path, const std::string& path) {
    if (rescue_path.empty()) {
        // The rescues this station kept for its clinic server while it was away.
        if (!db::isServerUri(path)) {
            throw std::invalid_argument(
                "db import-rescue without a RESCUE file imports the rescues this station kept "
                "for a clinic server: give --db postgresql://..., or the rescue file to import");
        }
        OpenedDatabase opened = openDatabaseAs(path);
        accounts::require(opened.actor, accounts::Permission::RunSession);
        const std::size_t waiting = records::pendingRescues(opened.database.path()).size();
        if (waiting == 0) {
            fmt::print("no rescue file of {} waits in {}\n", opened.database.path(),
                       db::serverRescueFolder());
            return;
        }
        if (importPendingRescuesSaying(opened.database, opened.actor) > 0)
            throw std::runtime_error("some rescue files could not be imported (said above)");
        return;
    }
    db::openRescueFile(rescue_path);  // refused before any database file is made
    OpenedDatabase opened = openDatabaseAs(path);
    db::Database& database = opened.database;
    const db::RescueImport r =
        records::importRescue(database, opened.actor, rescue_path, PlantParams{}.limits);
    printRescueImport(rescue_path, r, database.path());
}

double megabytes(std::int64_t bytes) { return static_cast<double>(bytes) / 1e6; }

void runCompact(const std::string& path, int batch, bool vacuum) {
    db::Database database = openDatabase(path);
    db::CompactionOptions options;
    options.batch_chunks = batch;
    const std::int64_t todo = db::chunksToCompact(database.connection());
    fmt::print("{}: {} chunks of older layouts to rewrite in layout {}\n", database.path(), todo,
               db::kTelemetryLayoutVersion);
    options.after_batch = [&](const db::CompactionProgress& p) {
        fmt::print("  {} of {} rewritten\n", p.chunks_rewritten, todo);
        return true;
    };
    const db::CompactionProgress p = db::compactTelemetry(database.connection(), options);
    fmt::print("{} chunks ({} samples) rewritten: {:.3f} MB -> {:.3f} MB of chunk data",
               p.chunks_rewritten, p.samples_rewritten, megabytes(p.bytes_before),
               megabytes(p.bytes_after));
    if (p.samples_rewritten > 0) {
        fmt::print(" ({:.1f} -> {:.1f} bytes a sample)",
                   static_cast<double>(p.bytes_before) / static_cast<double>(p.samples_rewritten),
                   static_cast<double>(p.bytes_after) / static_cast<double>(p.samples_rewritten));
    }
    fmt::print("\n");
    for (const std::string& r : p.refused) fmt::print(stderr, "  not rewritten: {}\n", r);
    if (vacuum) {
        database.connection().exec("VACUUM");
        fmt::print("vacuumed: the file gave the freed pages back\n");
    } else if (p.chunks_rewritten > 0) {
        fmt::print("the freed pages are reused by new sessions; --vacuum shrinks the file\n");
    }
    if (!p.refused.empty()) {
        throw std::runtime_error(
            fmt::format("{} chunks do not decode and were left as they are", p.refused.size()));
    }
}

void runBackup(const std::string& path, const std::string& to) {
    db::Database database = openDatabase(path);
    const db::BackupReport r = db::backupDatabase(database, to);
    fmt::print("{}: backed up to {}: {:.3f} MB, schema version {}, {} sessions, {} log samples\n",
               database.path(), r.path, megabytes(r.bytes), r.schema_version, r.sessions,
               r.log_samples);
    if (r.integrity_problems.empty()) {
        fmt::print("integrity check: ok\n");
    } else {
        for (const std::string& p : r.integrity_problems)
            fmt::print(stderr, "  integrity: {}\n", p);
    }
    if (r.audit.ok) {
        fmt::print("audit chain: ok ({} rows)\n", r.audit.rows_checked);
    } else {
        fmt::print(stderr, "  audit chain: {}\n", r.audit.problem);
    }
    if (!r.ok()) {
        throw std::runtime_error(fmt::format(
            "the backup '{}' did not pass its checks (above): it is kept for inspection, but do "
            "not restore from it; check the database itself with `exorehab-cli db init --db {}` "
            "and `exorehab-cli audit verify --db {}`",
            r.path, database.path(), database.path()));
    }
}

void runCopy(const std::string& from, const std::string& to) {
    if (!db::isServerUri(to)) {
        throw std::runtime_error(fmt::format(
            "--to {}: db copy moves a station's file into a clinic server; give the server's "
            "postgresql://[user@]host[:port]/database URI (a file is copied with `db backup`)",
            to));
    }
    db::checkCopySource(from);  // refused before the server is reached
    OpenedDatabase opened = openDatabaseAs(to);
    // It brings accounts, sessions and audit rows: an administrator's (or, on a server
    // without accounts yet, anyone's).
    accounts::require(opened.actor, accounts::Permission::ManageAccounts);
    const db::DatabaseCopy r =
        db::copyDatabase(from, opened.database, accounts::auditUser(opened.actor));
    fmt::print(
        "{}: copied into {} (schema version {}; rows without a station are "
        "attributed to '{}')\n",
        from, opened.database.path(), r.source_schema_version, r.station);
    for (const auto& [table, n] : r.rows) fmt::print("  {}: {}\n", table, n);
    fmt::print("  log samples: {}\n", r.samples);
    for (const std::string& w : r.renumbered_weights)
        fmt::print("  learned weights renumbered: {}\n", w);
    fmt::print("the file's audit chain: {} ({})\n",
               r.source_chain.ok ? "holds" : "does NOT hold: " + r.source_chain.problem,
               r.source_head);
    fmt::print("recorded on the server's chain as audit row {} (database.copy)\n", r.verdict_row);
    if (!r.source_chain.ok) {
        fmt::print(stderr,
                   "warning: the file's audit chain does not verify ({}); its rows were copied "
                   "as they are and the server's row {} says so\n",
                   r.source_chain.problem, r.verdict_row);
    }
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
    auto rescue = std::make_shared<std::string>();
    CLI::App* import = db->add_subcommand(
        "import-rescue",
        "bring back a session kept in a rescue file (written beside the database when its file "
        "was removed or replaced during the session): a new session, its log and events, the "
        "learned weights as the subject's next version; or, for a clinic server, the rest of a "
        "session that went on while the server was away, closing its row there");
    import->add_option("RESCUE", *rescue,
                       "the rescue file, <database>.rescue-<session>-<time>.sqlite; none, with a "
                       "server's --db: every rescue this station kept for that server");
    addDbOption(*import, *path);
    import->callback([rescue, path] { runImportRescue(*rescue, *path);
});

auto batch = std::make_shared<int>(100);
auto vacuum = std::make_shared<bool>(false);
CLI::App* compact = db->add_subcommand(
    "compact",
    "rewrite the 1 kHz log's chunks of older layouts (1, 2) in the current, smaller one, "
    "a batch per transaction: interrupted, it loses nothing and carries on when run again");
addDbOption(*compact, *path);
compact->add_option("--batch", *batch, "chunks per transaction (default 100)")
    ->check(CLI::PositiveNumber);
compact->add_flag("--vacuum", *vacuum,
                  "then VACUUM, so the file shrinks (needs as much free disk as the file)");
compact->callback([path, batch, vacuum] { runCompact(*path, *batch, *vacuum); });

auto to = std::make_shared<std::string>();
CLI::App* backup = db->add_subcommand(
    "backup",
    "a consistent copy of the database as of now, taken while sessions record (SQLite's "
    "online backup API), then checked: its integrity and its audit chain");
addDbOption(*backup, *path);
backup->add_option("--to", *to, "the new file (never overwritten)")->required();
backup->callback([path, to] { runBackup(*path, *to); });

auto from = std::make_shared<std::string>();
auto server = std::make_shared<std::string>();
CLI::App* copy = db->add_subcommand(
    "copy",
    "move a station's database file into a clinic server, in one transaction: subjects, "
    "exercises and accounts merged by code and name (a clash refused, both rows shown), "
    "sessions with their logs as they are, weights, impedance, the audit trail re-chained "
    "on the server and a row recording the file's own chain's verdict");
copy->add_option("--from", *from, "FILE: the station's ExoRehab database file (read only)")
    ->required();
copy->add_option("--to", *server,
                 "URI: the server, postgresql://[user@]host[:port]/database (its password "
                 "from ~/.pgpass or PGSERVICEFILE)")
    ->required();
addLoginOptions(*copy);
copy->callback([from, server] { runCopy(*from, *server); });
}  // namespace exo::cli

}  // namespace exo::cli
