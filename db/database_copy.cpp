#include "db/database_copy.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <span>
#include <variant>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "db/audit_actions.h"
#include "db/db_error.h"
#include "db/integrity_check.h"
#include "db/migrations.h"
#include "db/statement.h"
#include "db/transaction.h"
#include "db/utc_time.h"

namespace exo::db {
namespace {

// One column's value, as the server's column type reads it.
using Value =
    std::variant<std::monostate, std::int64_t, double, std::string, std::vector<std::uint8_t>>;
enum class Type { Int, Real, Text, Blob };

std::string shown(const Value& v) {
    if (std::holds_alternative<std::monostate>(v)) return "NULL";
    if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
    if (const auto* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
    if (const auto* s = std::get_if<std::string>(&v)) return fmt::format("'{}'", *s);
    return fmt::format("({} bytes)", std::get<std::vector<std::uint8_t>>(v).size());
}

Value read(const Statement& st, int column, Type type) {
    if (st.isNull(column)) return std::monostate{};
    switch (type) {
        case Type::Int:
            return st.getInt(column);
        case Type::Real:
            return st.getDouble(column);
        case Type::Text:
            return st.getText(column);
        case Type::Blob:
            return st.getBlob(column);
    }
    return std::monostate{};
}

void bind(Statement& st, int index, const Value& v) {
    if (const auto* i = std::get_if<std::int64_t>(&v)) {
        st.bind(index, *i);
    } else if (const auto* d = std::get_if<double>(&v)) {
        st.bind(index, *d);
    } else if (const auto* s = std::get_if<std::string>(&v)) {
        st.bind(index, std::string_view(*s));
    } else if (const auto* b = std::get_if<std::vector<std::uint8_t>>(&v)) {
        st.bind(index, std::span<const std::uint8_t>(*b));
    } else {
        st.bindNull(index);
    }
}

struct Column {
    std::string name;
    Type type;
};

// A table's columns on the server, with their types, in the file's order; a column of the
// file that the server lacks would be lost: refused.
std::vector<Column> columnsOf(Connection& from, Connection& to, const std::string& table) {
    std::map<std::string, Type> server;
    Statement pg = to.prepare(
        "SELECT column_name, data_type FROM information_schema.columns WHERE table_schema = "
        "current_schema() AND table_name = ?");
    pg.bind(1, table);
    while (pg.step()) {
        const std::string type = pg.getText(1);
        server[pg.getText(0)] = type == "bigint" || type == "integer" ? Type::Int
                                : type == "double precision"          ? Type::Real
                                : type == "bytea"                     ? Type::Blob
                                                                      : Type::Text;
    }
    std::vector<Column> out;
    Statement file = from.prepare("SELECT name FROM pragma_table_info(?) ORDER BY cid");
    file.bind(1, table);
    while (file.step()) {
        const std::string name = file.getText(0);
        const auto found = server.find(name);
        if (found == server.end()) {
            throw DbError(
                fmt::format("the server '{}' has no column {}.{} that the file '{}' "
                            "has: bring the server to this build's schema first",
                            to.path(), table, name, from.path()));
        }
        out.push_back({name, found->second});
    }
    return out;
}

using Row = std::vector<Value>;
using IdMap = std::map<std::int64_t, std::int64_t>;

int indexOf(const std::vector<Column>& columns, const std::string& name) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
        if (columns[i].name == name) return static_cast<int>(i);
    }
    throw DbError(fmt::format("no column {} where the copy expects one", name));
}

std::string columnList(const std::vector<Column>& columns, const std::set<std::string>& skip) {
    std::string out;
    for (const Column& c : columns) {
        if (skip.count(c.name) != 0) continue;
        if (!out.empty()) out += ", ";
        out += c.name;
    }
    return out;
}

std::vector<Row> readAll(Connection& c, const std::string& table,
                         const std::vector<Column>& columns, const std::string& order) {
    Statement st =
        c.prepare(fmt::format("SELECT {} FROM {} {}", columnList(columns, {}), table, order));
    std::vector<Row> rows;
    while (st.step()) {
        Row r;
        for (std::size_t i = 0; i < columns.size(); ++i)
            r.push_back(read(st, static_cast<int>(i), columns[i].type));
        rows.push_back(std::move(r));
    }
    return rows;
}

// An INSERT of a table's rows without the columns in `skip`, prepared once; returning the new
// id when `returning_id`.
class Inserter {
  public:
    Inserter(Connection& to, const std::string& table, const std::vector<Column>& columns,
             const std::set<std::string>& skip, bool returning_id)
        : returning_id_(returning_id), st_(prepare(to, table, columns, skip, returning_id)) {
        for (std::size_t i = 0; i < columns.size(); ++i) {
            if (skip.count(columns[i].name) == 0) bound_.push_back(i);
        }
    }
    std::int64_t operator()(const Row& row) {
        st_.reset();
        int index = 1;
        for (const std::size_t i : bound_) bind(st_, index++, row[i]);
        if (!returning_id_) {
            st_.run();
            return 0;
        }
        st_.step();
        const std::int64_t id = st_.getInt(0);
        st_.reset();
        return id;
    }

  private:
    static Statement prepare(Connection& to, const std::string& table,
                             const std::vector<Column>& columns, const std::set<std::string>& skip,
                             bool returning_id) {
        std::string marks;
        for (const Column& c : columns) {
            if (skip.count(c.name) != 0) continue;
            marks += marks.empty() ? "?" : ", ?";
        }
        return to.prepare(fmt::format("INSERT INTO {} ({}) VALUES ({}){}", table,
                                      columnList(columns, skip), marks,
                                      returning_id ? " RETURNING id" : ""));
    }
    bool returning_id_;
    std::vector<std::size_t> bound_;
    Statement st_;
};

std::int64_t insert(Connection& to, const std::string& table, const std::vector<Column>& columns,
                    const Row& row, const std::set<std::string>& skip, bool returning_id) {
    return Inserter(to, table, columns, skip, returning_id)(row);
}

std::int64_t asInt(const Value& v) { return std::get<std::int64_t>(v); }

Value mapped(const Value& v, const IdMap& ids) {
    if (std::holds_alternative<std::monostate>(v)) return v;
    const auto found = ids.find(asInt(v));
    return found == ids.end() ? Value(std::monostate{}) : Value(found->second);
}

// Rows of a table merged by a unique key (exercise's name, account's user_name, subject's
// code): the server's identical row is used, a new key is inserted, a different row is a
// clash. `compared` are the fields that must agree.
struct MergeRule {
    std::string table;
    std::string key;
    std::string what;  // "subject", as messages name it
    std::set<std::string> not_compared;
};

void merge(Connection& from, Connection& to, const MergeRule& rule, IdMap& ids, DatabaseCopy& out,
           std::vector<std::string>& clashes,
           const std::function<bool(std::int64_t, std::int64_t)>& same_details = {}) {
    const std::vector<Column> columns = columnsOf(from, to, rule.table);
    const int id_at = indexOf(columns, "id");
    const int key_at = indexOf(columns, rule.key);
    for (const Row& row : readAll(from, rule.table, columns, "ORDER BY id")) {
        Statement there = to.prepare(fmt::format("SELECT {} FROM {} WHERE {} = ?",
                                                 columnList(columns, {}), rule.table, rule.key));
        bind(there, 1, row[static_cast<std::size_t>(key_at)]);
        if (!there.step()) {
            ids[asInt(row[static_cast<std::size_t>(id_at)])] =
                insert(to, rule.table, columns, row, {"id"}, true);
            ++out.rows[rule.table];
            continue;
        }
        std::string differing;
        for (std::size_t i = 0; i < columns.size(); ++i) {
            if (columns[i].name == "id" || rule.not_compared.count(columns[i].name) != 0) continue;
            const Value server = read(there, static_cast<int>(i), columns[i].type);
            if (server != row[i]) {
                differing += fmt::format("{}{}: {} in the file, {} on the server",
                                         differing.empty() ? "" : "; ", columns[i].name,
                                         shown(row[i]), shown(server));
            }
        }
        const std::int64_t server_id = there.getInt(id_at);
        const std::int64_t file_id = asInt(row[static_cast<std::size_t>(id_at)]);
        if (differing.empty() && same_details && !same_details(file_id, server_id)) {
            differing = "its details (joints) differ";
        }
        if (!differing.empty()) {
            clashes.push_back(fmt::format("{} {} (file id {}, server id {}): {}", rule.what,
                                          shown(row[static_cast<std::size_t>(key_at)]), file_id,
                                          server_id, differing));
            continue;
        }
        ids[file_id] = server_id;
        ++out.rows["merged " + rule.table];
    }
}

// Copies every row of `table` (ordered by `order`), replacing the columns in `maps` through
// their id maps and leaving out `skip` (the id, which the server gives: returned into `ids`
// when given).
void copyTable(Connection& from, Connection& to, const std::string& table,
               const std::map<std::string, const IdMap*>& maps, const std::set<std::string>& skip,
               IdMap* ids, DatabaseCopy& out, const std::string& order = "ORDER BY rowid",
               const std::function<void(const std::vector<Column>&, Row&)>& adjust = {}) {
    const std::vector<Column> columns = columnsOf(from, to, table);
    std::vector<std::pair<int, const IdMap*>> mapped_columns;
    for (const auto& [name, map] : maps) mapped_columns.emplace_back(indexOf(columns, name), map);
    const int id_at = ids ? indexOf(columns, "id") : -1;
    Inserter insert_row(to, table, columns, skip, ids != nullptr);
    // Row by row (a station's log may be larger than memory).
    Statement st =
        from.prepare(fmt::format("SELECT {} FROM {} {}", columnList(columns, {}), table, order));
    while (st.step()) {
        Row row;
        for (std::size_t i = 0; i < columns.size(); ++i)
            row.push_back(read(st, static_cast<int>(i), columns[i].type));
        for (const auto& [at, map] : mapped_columns) {
            row[static_cast<std::size_t>(at)] = mapped(row[static_cast<std::size_t>(at)], *map);
        }
        if (adjust) adjust(columns, row);
        const std::int64_t id = insert_row(row);
        if (ids) (*ids)[asInt(row[static_cast<std::size_t>(id_at)])] = id;
        ++out.rows[table];
    }
}

bool sameJoints(Connection& from, Connection& to, std::int64_t file_id, std::int64_t server_id) {
    const auto joints = [](Connection& c, std::int64_t id) {
        Statement st = c.prepare(
            "SELECT joint, a_rad, b_rad, omega_rad_s, phi_rad FROM exercise_joint WHERE "
            "exercise_id = ? ORDER BY joint");
        st.bind(1, id);
        std::vector<std::vector<double>> out;
        while (st.step()) {
            out.push_back({static_cast<double>(st.getInt(0)), st.getDouble(1), st.getDouble(2),
                           st.getDouble(3), st.getDouble(4)});
        }
        return out;
    };
    return joints(from, file_id) == joints(to, server_id);
}

// Whom the file's rows that name no station are attributed to: the station its latest
// sessions, commissioning records or checks name, else the file's own name.
std::string sourceStation(Connection& from, const std::string& path) {
    for (const char* sql :
         {"SELECT station FROM session WHERE station IS NOT NULL ORDER BY id DESC LIMIT 1",
          "SELECT station FROM commissioning ORDER BY id DESC LIMIT 1",
          "SELECT station FROM station_check ORDER BY id DESC LIMIT 1"}) {
        Statement st = from.prepare(sql);
        if (st.step() && !st.isNull(0)) return st.getText(0);
    }
    return "file " + std::filesystem::path(path).filename().string();
}

// The file's identity: its chain's first row (its hash covers that row's time and content),
// the same however much the file records afterwards. Empty for a file with no audit row.
std::string firstRowOf(Connection& from) {
    Statement first = from.prepare("SELECT id, hash FROM audit ORDER BY id LIMIT 1");
    if (!first.step()) return {};
    return fmt::format("row {}, sha256 {}", first.getInt(0), first.getText(1));
}

// The same file copied before: its sessions would be there twice. At the same head, nothing is
// new; past it, what it recorded since cannot be told apart from what was copied then by db
// copy alone (it copies a whole file), so it is refused too.
void refuseACopiedFile(Connection& to, const std::string& path, const DatabaseCopy& out) {
    if (out.source_first_row.empty()) return;
    Statement before = to.prepare(
        "SELECT id, t_utc, changes FROM audit WHERE action = ? AND (changes LIKE ? OR changes "
        "LIKE ?) ORDER BY id DESC LIMIT 1");
    before.bind(1, audit_action::kDatabaseCopy)
        .bind(2, fmt::format("%\"source_head\":\"{}\"%", out.source_head))
        .bind(3, fmt::format("%\"source_first_row\":\"{}\"%", out.source_first_row));
    if (!before.step()) return;
    const auto copied = nlohmann::json::parse(before.getText(2), nullptr, false);
    const std::string then =
        copied.is_object() ? copied.value("source_head", std::string()) : std::string();
    if (then == out.source_head) {
        throw ValidationError(fmt::format(
            "'{}' was already copied into {} (audit row {}, {}): its {} is there; a file copied "
            "again would bring its sessions twice",
            path, to.path(), before.getInt(0), before.getText(1), out.source_head));
    }
    throw ValidationError(fmt::format(
        "'{}' was already copied into {} (audit row {}, {}, at its {}) and has recorded since "
        "(now at its {}): db copy moves a whole file once, and a second copy would bring the "
        "sessions copied then twice. A station that has moved in records on the server (--db "
        "{}); what this file recorded since stays in it",
        path, to.path(), before.getInt(0), before.getText(1), then, out.source_head, to.path()));
}

Connection openSource(const std::string& path, int& version) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw ValidationError(fmt::format(
            "no file '{}': --from names a station's ExoRehab database file (SQLite)", path));
    }
    std::optional<Connection> opened;
    try {
        opened.emplace(path, Connection::Mode::ReadOnly);
        version = checkOwnershipAndVersion(*opened);
    } catch (const DbError& e) {
        throw ValidationError(fmt::format(
            "'{}' cannot be copied: {} (--from names a station's ExoRehab database file)", path,
            e.what()));
    }
    Connection c = std::move(*opened);
    if (version == 0) {
        throw ValidationError(fmt::format(
            "'{}' is an empty SQLite file, not an ExoRehab database: --from names a station's "
            "ExoRehab database file",
            path));
    }
    if (version < latestSchemaVersion()) {
        throw ValidationError(fmt::format(
            "'{}' is at schema version {}, this build's is {}: bring it up to date first with "
            "`exorehab-cli db init --db {}` (it migrates the file), then copy it",
            path, version, latestSchemaVersion(), path));
    }
    std::string problems;
    for (const std::string& p : integrityProblems(c)) problems += "\n  " + p;
    if (!problems.empty()) {
        throw ValidationError(fmt::format(
            "'{}' fails SQLite's integrity check, it is not copied:{}", path, problems));
    }
    if (const std::int64_t running =
            c.queryInt("SELECT count(*) FROM session WHERE status = 'running'");
        running > 0) {
        throw ValidationError(fmt::format(
            "'{}' has {} session(s) still running: copy the file once they have ended (a "
            "session a crash left running is marked interrupted by `exorehab-cli db init --db "
            "{}`)",
            path, running, path));
    }
    return c;
}

const std::set<std::string> kObjectTypesWithIds = {"subject", "exercise", "session", "account"};

}  // namespace

void checkCopySource(const std::string& from) {
    int version = 0;
    openSource(from, version);
}

DatabaseCopy copyDatabase(const std::string& path, Database& database, const AuditUser& by) {
    Connection& to = database.connection();
    if (!to.isServer()) {
        throw ValidationError(fmt::format(
            "--to {}: db copy moves a station's file into a clinic server; give the server's "
            "postgresql://[user@]host[:port]/database URI",
            to.path()));
    }
    DatabaseCopy out;
    out.from = path;
    Connection from = openSource(path, out.source_schema_version);
    out.source_chain = audit::verify(from);
    {
        Statement head = from.prepare("SELECT last_id, hash FROM audit_head WHERE id = 1");
        out.source_head = head.step() ? fmt::format("audit head: row {}, sha256 {}", head.getInt(0),
                                                    head.getText(1))
                                      : "audit head: none";
    }
    out.station = sourceStation(from, path);
    out.source_first_row = firstRowOf(from);
    refuseACopiedFile(to, path, out);

    Transaction tx(to);
    IdMap exercises, accounts, subjects, sessions, weights;
    std::vector<std::string> clashes;
    merge(from, to, {"exercise", "name", "exercise", {"created_at"}}, exercises, out, clashes,
          [&](std::int64_t f, std::int64_t s) { return sameJoints(from, to, f, s); });
    // An account's password, failed attempts and lock are the server's own.
    merge(from, to,
          {"account",
           "user_name",
           "account",
           {"created_at", "password_hash", "failed_attempts", "locked_until", "disabled"}},
          accounts, out, clashes);
    merge(from, to, {"subject", "code", "subject", {"created_at", "updated_at"}}, subjects, out,
          clashes);
    if (!clashes.empty()) {
        std::string all;
        for (const std::string& c : clashes) all += "\n  " + c;
        throw ValidationError(fmt::format(
            "'{}' was not copied into {}: {} row(s) of the file clash with the server's rows of "
            "the same name or code (edit one side so they agree, or rename one):{}",
            path, to.path(), clashes.size(), all));
    }
    // The joints of the exercises new on the server.
    {
        const std::vector<Column> columns = columnsOf(from, to, "exercise_joint");
        for (const Row& row :
             readAll(from, "exercise_joint", columns, "ORDER BY exercise_id, joint")) {
            const std::int64_t file_id = asInt(row[0]);
            Row r = row;
            r[0] = exercises.at(file_id);
            const std::int64_t exists = [&] {
                Statement st = to.prepare(
                    "SELECT count(*) FROM exercise_joint WHERE exercise_id = ? AND joint = ?");
                st.bind(1, asInt(r[0])).bind(2, asInt(r[1]));
                st.step();
                return st.getInt(0);
            }();
            if (exists == 0) {
                insert(to, "exercise_joint", columns, r, {}, false);
                ++out.rows["exercise_joint"];
            }
        }
    }
    // Sessions first without the weights they started from (the weights name their session).
    copyTable(from, to, "session",
              {{"subject_id", &subjects}, {"exercise_id", &exercises}, {"user_id", &accounts}},
              {"id"}, &sessions, out, "ORDER BY id",
              [&](const std::vector<Column>& columns, Row& row) {
                  row[static_cast<std::size_t>(indexOf(columns, "initial_weights_id"))] =
                      std::monostate{};
                  auto& station = row[static_cast<std::size_t>(indexOf(columns, "station"))];
                  if (std::holds_alternative<std::monostate>(station)) station = out.station;
              });
    // Weights keep their version unless the server's subject already has it for that kind:
    // then they follow the server's versions.
    {
        const std::vector<Column> columns = columnsOf(from, to, "learned_weights");
        const int id_at = indexOf(columns, "id");
        const int subject_at = indexOf(columns, "subject_id");
        const int kind_at = indexOf(columns, "controller_kind");
        const int version_at = indexOf(columns, "version");
        const int session_at = indexOf(columns, "session_id");
        std::map<std::pair<std::int64_t, std::string>, std::int64_t> offsets;
        for (Row row : readAll(from, "learned_weights", columns, "ORDER BY id")) {
            const std::int64_t file_id = asInt(row[static_cast<std::size_t>(id_at)]);
            row[static_cast<std::size_t>(subject_at)] =
                mapped(row[static_cast<std::size_t>(subject_at)], subjects);
            row[static_cast<std::size_t>(session_at)] =
                mapped(row[static_cast<std::size_t>(session_at)], sessions);
            const std::int64_t subject = asInt(row[static_cast<std::size_t>(subject_at)]);
            const std::string kind = std::get<std::string>(row[static_cast<std::size_t>(kind_at)]);
            const auto key = std::make_pair(subject, kind);
            if (offsets.count(key) == 0) {
                Statement st = to.prepare(
                    "SELECT coalesce(max(version), 0) FROM learned_weights WHERE subject_id = ? "
                    "AND controller_kind = ?");
                st.bind(1, subject).bind(2, kind);
                st.step();
                offsets[key] = st.getInt(0);
            }
            const std::int64_t version = asInt(row[static_cast<std::size_t>(version_at)]);
            if (offsets[key] > 0) {
                row[static_cast<std::size_t>(version_at)] = version + offsets[key];
                out.renumbered_weights.push_back(
                    fmt::format("subject id {} on the server, {}: version {} -> {}", subject, kind,
                                version, version + offsets[key]));
            }
            weights[file_id] = insert(to, "learned_weights", columns, row, {"id"}, true);
            ++out.rows["learned_weights"];
        }
    }
    {
        Statement read = from.prepare(
            "SELECT id, initial_weights_id FROM session WHERE initial_weights_id IS NOT NULL");
        Statement set = to.prepare("UPDATE session SET initial_weights_id = ? WHERE id = ?");
        while (read.step()) {
            set.reset();
            const auto found = weights.find(read.getInt(1));
            set.bind(1, found == weights.end() ? std::optional<std::int64_t>()
                                               : std::optional<std::int64_t>(found->second));
            set.bind(2, sessions.at(read.getInt(0))).run();
        }
    }
    const std::map<std::string, const IdMap*> by_session = {{"session_id", &sessions}};
    copyTable(from, to, "telemetry_chunk", by_session, {"id"}, nullptr, out,
              "ORDER BY session_id, seq");
    copyTable(from, to, "session_event", by_session, {"id"}, nullptr, out, "ORDER BY id");
    copyTable(from, to, "session_impedance", by_session, {}, nullptr, out, "ORDER BY session_id");
    copyTable(from, to, "session_impedance_joint", by_session, {}, nullptr, out,
              "ORDER BY session_id, joint");
    copyTable(from, to, "assessment_segment", by_session, {}, nullptr, out,
              "ORDER BY session_id, seq");
    copyTable(from, to, "commissioning", {{"user_id", &accounts}}, {"id"}, nullptr, out,
              "ORDER BY id");
    copyTable(from, to, "station_check", {{"user_id", &accounts}}, {"id"}, nullptr, out,
              "ORDER BY id");
    out.samples = from.queryInt("SELECT coalesce(sum(sample_count), 0) FROM telemetry_chunk");

    // The file's audit trail, re-chained on the server: each row as it was, with its own time
    // and station, its user and object ids those of the server.
    const std::map<std::string, const IdMap*> object_ids = {{"subject", &subjects},
                                                            {"exercise", &exercises},
                                                            {"session", &sessions},
                                                            {"account", &accounts}};
    std::int64_t audit_rows = 0;
    for (const AuditRow& row : audit::list(from)) {
        AuditRecord r;
        if (row.user_id) {
            const Value user = mapped(*row.user_id, accounts);
            if (const auto* id = std::get_if<std::int64_t>(&user)) r.user_id = *id;
        }
        r.user_name = row.user_name;
        r.action = row.action;
        r.object_type = row.object_type;
        r.object_id = row.object_id;
        if (const auto map = object_ids.find(row.object_type); map != object_ids.end()) {
            try {
                const auto found = map->second->find(std::stoll(row.object_id));
                if (found != map->second->end()) r.object_id = std::to_string(found->second);
            } catch (const std::exception&) {  // not an id: kept as it is
            }
        }
        r.subject_code = row.subject_code;
        r.changes = row.changes;
        r.at = parseIsoUtc(row.t_utc);
        if (!r.at) {
            throw DbError(fmt::format("'{}': audit row {} has a time '{}' that is not ISO-8601 UTC",
                                      path, row.id, row.t_utc));
        }
        r.station = row.station.value_or(out.station);
        audit::append(to, r);
        ++audit_rows;
    }
    out.rows["audit"] = audit_rows;

    std::int64_t total = 0;
    nlohmann::json rows = nlohmann::json::object();
    for (const auto& [table, n] : out.rows) {
        rows[table] = n;
        if (!table.starts_with("merged ")) total += n;
    }
    AuditRecord verdict =
        auditRecord(by, audit_action::kDatabaseCopy, audit_object::kDatabase, path);
    verdict.changes =
        nlohmann::json{
            {"from", path},
            {"station", out.station},
            {"rows", total},
            {"tables", rows},
            {"source_chain", out.source_chain.ok ? std::string("holds") : out.source_chain.problem},
            {"source_head", out.source_head},
            {"source_first_row", out.source_first_row}}
            .dump();
    out.verdict_row = audit::append(to, verdict);
    tx.commit();
    return out;
}

}  // namespace exo::db
