// `session list|show|export` (and `session run`, in session_run_command.cpp).
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "db/session_repository.h"
#include "db/telemetry_log.h"
#include "services/records/session_records.h"
#include "services/session/session_export.h"

namespace exo::cli {

void addSessionRunCommand(CLI::App& session);
void addSessionAssessCommands(CLI::App& session);  // session_assess_command.cpp

namespace {

struct SessionOptions {
    std::string db;
    std::int64_t id = 0;
    bool json = false;
    std::string csv;
    std::string json_file;
};

nlohmann::json optionalText(const std::optional<std::string>& s) {
    return s ? nlohmann::json(*s) : nlohmann::json();
}

nlohmann::json parsedOrNull(const std::optional<std::string>& s) {
    if (!s) return nullptr;
    auto j = nlohmann::json::parse(*s, nullptr, false);
    return j.is_discarded() ? nlohmann::json(*s) : j;
}

// The keys scripts read: keep them.
nlohmann::json listEntry(const db::SessionRecord& r) {
    return {{"id", r.id},
            {"subject", r.subject_code},
            {"exercise", r.exercise_name},
            {"status", db::toString(r.status)},
            {"started_at", r.started_at},
            {"ended_at", optionalText(r.ended_at)},
            {"end_reason", optionalText(r.end_reason)},
            // s of the exercise's own clock; null for a session stored before schema 11.
            {"exercise_delivered_s",
             r.exercise ? nlohmann::json(r.exercise->delivered) : nlohmann::json()},
            {"exercise_planned_s",
             r.exercise ? nlohmann::json(r.exercise->planned) : nlohmann::json()}};
}

void runList(const SessionOptions& o) {
    db::Database database = openDatabase(o.db);
    const auto sessions = db::SessionRepository(database.connection()).list();
    if (o.json) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& r : sessions) j.push_back(listEntry(r));
        fmt::print("{}\n", j.dump(2));
        return;
    }
    fmt::print("{:>4}  {:<12} {:<16} {:<11} {:<24}  {}\n", "id", "subject", "exercise", "status",
               "started", "end reason");
    for (const auto& r : sessions) {
        fmt::print("{:>4}  {:<12} {:<16} {:<11} {:<24}  {}\n", r.id, r.subject_code,
                   r.exercise_name, db::toString(r.status), r.started_at,
                   r.end_reason.value_or(""));
    }
}

void runShow(const SessionOptions& o) {
    db::Database database = openDatabase(o.db);
    const db::SessionRecord r = db::SessionRepository(database.connection()).get(o.id);
    const db::TelemetryLogReader log(database.connection());
    const auto totals = log.totals(r.id);
    nlohmann::json j = listEntry(r);
    j["controller"] = r.controller_kind;
    j["backend"] = r.backend;
    j["station"] = r.station ? nlohmann::json(*r.station) : nlohmann::json();
    j["realtime"] = r.realtime;
    j["initial_weights_id"] =
        r.initial_weights_id ? nlohmann::json(*r.initial_weights_id) : nlohmann::json();
    j["log"] = {{"chunks", totals.chunks},
                {"samples", totals.samples},
                {"bytes", totals.bytes},
                {"t_last", totals.t_last},
                {"first_cycle", totals.first_cycle},
                {"last_cycle", totals.last_cycle}};
    j["timing"] = parsedOrNull(r.timing_json);
    j["metrics"] = parsedOrNull(r.metrics_json);
    j["events"] = services::storedEventsJson(log, r.id);
    if (o.json) {
        j["exercise_snapshot"] = r.exercise_snapshot;
        j["config_snapshot"] = r.config_snapshot;
        fmt::print("{}\n", j.dump(2));
        return;
    }
    fmt::print("{}\n--- exercise snapshot ---\n{}--- config snapshot ---\n{}\n", j.dump(2),
               r.exercise_snapshot, r.config_snapshot);
}

void runExport(const SessionOptions& o) {
    OpenedDatabase opened = openDatabaseAs(o.db);
    db::Database& database = opened.database;
    if (o.csv.empty() && o.json_file.empty()) {
        throw std::invalid_argument(
            "give --csv FILE (the 1 kHz log), --json FILE (the summary) or both");
    }
    if (!o.json_file.empty()) {
        records::exportSessionJson(database, opened.actor, o.id, o.json_file);
        fmt::print("session {}: summary written to {}\n", o.id, o.json_file);
    }
    if (o.csv.empty()) return;
    const std::int64_t rows = records::exportSessionCsv(database, opened.actor, o.id, o.csv);
    fmt::print("session {}: {} rows written to {}\n", o.id, rows, o.csv);
}

}  // namespace

void addSessionCommand(CLI::App& app) {
    auto o = std::make_shared<SessionOptions>();
    CLI::App* session = app.add_subcommand("session", "recorded sessions");
    session->require_subcommand(1);
    addSessionRunCommand(*session);
    addSessionAssessCommands(*session);

    CLI::App* list = session->add_subcommand("list", "list sessions");
    addDbOption(*list, o->db);
    list->add_flag("--json", o->json,
                   "as JSON: [{id, subject, exercise, status, started_at, ended_at, end_reason, "
                   "exercise_delivered_s, exercise_planned_s}]");
    list->callback([o] { runList(*o); });

    CLI::App* show =
        session->add_subcommand("show", "one session: row, log totals, events, snapshots");
    addDbOption(*show, o->db);
    show->add_option("--id", o->id, "N")->required();
    show->add_flag("--json", o->json, "as one JSON object");
    show->callback([o] { runShow(*o); });

    CLI::App* exp = session->add_subcommand(
        "export", "write a session's 1 kHz log as CSV and/or its summary as JSON");
    addDbOption(*exp, o->db);
    exp->add_option("--id", o->id, "N")->required();
    exp->add_option("--csv", o->csv,
                    "FILE: the columns of `simulate --csv`, under a '# ' line of their units");
    exp->add_option("--json", o->json_file,
                    "FILE: metadata, metrics, timing and events of the session");
    exp->callback([o] { runExport(*o); });
}

}  // namespace exo::cli
