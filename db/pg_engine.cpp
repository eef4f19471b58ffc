// The PostgreSQL engine of Connection and Statement, through libpq (the C client): with
// sqlite_engine.cpp and pg_change_listener.cpp, the only files that call a database
// engine's C API. Connection,
// Statement and Transaction already own the RAII and the transaction model, so libpqxx's
// own transaction objects would only duplicate them.
//
// Statements: the repositories' `?` / `?N` become `$N` (pg_placeholders.cpp); each run is
// one PQexecParams round trip (the unnamed statement: no server-side statement to name,
// track and free per Statement). Parameters go typed (int8, float8, text; bytea in binary),
// results come back as text and are parsed here without the C locale's help (from_chars).
#include <charconv>
#include <cstring>
#include <utility>

#include <fmt/format.h>
#include <libpq-fe.h>

#include "db/db_error.h"
#include "db/engine.h"
#include "db/pg_placeholders.h"
#include "db/statement.h"

namespace exo::db::engine {
namespace {

// Type OIDs of pg_type.dat (stable across server versions).
constexpr Oid kInt8 = 20;
constexpr Oid kText = 25;
constexpr Oid kFloat8 = 701;
constexpr Oid kBytea = 17;

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

// "message (SQLSTATE xxxxx): detail", from a failed result, or the connection's message.
std::string errorOf(PGconn* conn, const PGresult* result) {
    const char* primary = result ? PQresultErrorField(result, PG_DIAG_MESSAGE_PRIMARY) : nullptr;
    if (!primary) return trimmed(PQerrorMessage(conn));
    std::string text = primary;
    if (const char* state = PQresultErrorField(result, PG_DIAG_SQLSTATE)) {
        text += fmt::format(" (SQLSTATE {})", state);
    }
    if (const char* detail = PQresultErrorField(result, PG_DIAG_MESSAGE_DETAIL)) {
        text += fmt::format(": {}", detail);
    }
    if (PQstatus(conn) == CONNECTION_BAD) text += "; the connection to the server was lost";
    return text;
}

// The SQLite primary result code nearest to a server's SQLSTATE, so that the callers that
// tell a full disk or a busy database from a bad argument (DbError::sqliteCode) keep doing so.
int sqliteCodeOf(PGconn* conn, const PGresult* result) {
    constexpr int kError = 1, kBusy = 5, kNoMem = 7, kReadOnly = 8, kIoErr = 10, kFull = 13,
                  kConstraint = 19;
    if (PQstatus(conn) == CONNECTION_BAD) return kIoErr;
    const char* state = result ? PQresultErrorField(result, PG_DIAG_SQLSTATE) : nullptr;
    if (!state) return kError;
    const std::string_view s(state);
    if (s == "53100") return kFull;                                  // disk_full
    if (s == "53200") return kNoMem;                                 // out_of_memory
    if (s.starts_with("23") || s == "P0001") return kConstraint;     // our triggers' RAISE
    if (s == "55P03" || s == "40P01" || s == "40001") return kBusy;  // locks, deadlock
    if (s == "25006") return kReadOnly;                              // read_only_sql_transaction
    if (s.starts_with("08") || s.starts_with("58")) return kIoErr;   // connection, system
    return kError;
}

std::string firstWords(std::string_view sql) {
    const auto end = sql.find_first_of("(\n");
    return std::string(sql.substr(0, end));
}

using Result = std::unique_ptr<PGresult, decltype(&PQclear)>;

class PgConnection;

class PgStatement final : public StatementEngine {
  public:
    PgStatement(const Connection& owner, PgConnection& conn, std::string_view sql);

    void bindInt(int index, std::int64_t value) override {
        set(index, kInt8, fmt::format("{}", value), 0);
    }
    void bindDouble(int index, double value) override {
        // Shortest text that reads back to the same double; float8in's words for the rest.
        std::string text = value != value        ? "NaN"
                           : value == 1.0 / 0.0  ? "Infinity"
                           : value == -1.0 / 0.0 ? "-Infinity"
                                                 : fmt::format("{}", value);
        set(index, kFloat8, std::move(text), 0);
    }
    void bindText(int index, std::string_view text) override {
        set(index, kText, std::string(text), 0);
    }
    void bindBlob(int index, std::span<const std::uint8_t> blob) override {
        set(index, kBytea, std::string(reinterpret_cast<const char*>(blob.data()), blob.size()), 1);
    }
    void bindNull(int index) override {
        Param& p = param(index);
        p = Param{};
    }
    bool step() override;
    void reset() override {
        result_.reset();
        row_ = -1;
        for (Param& p : params_) p = Param{};
    }
    bool isNull(int column) const override { return PQgetisnull(current(), row_, column) != 0; }
    std::int64_t getInt(int column) const override;
    double getDouble(int column) const override;
    std::string getText(int column) const override {
        return std::string(PQgetvalue(current(), row_, column),
                           static_cast<std::size_t>(PQgetlength(current(), row_, column)));
    }
    std::vector<std::uint8_t> getBlob(int column) const override;

  private:
    struct Param {
        bool null = true;
        Oid type = 0;
        int format = 0;
        std::string value;
    };
    Param& param(int index);
    void set(int index, Oid type, std::string value, int format) {
        Param& p = param(index);
        p.null = false;
        p.type = type;
        p.format = format;
        p.value = std::move(value);
    }
    const PGresult* current() const;

    const Connection* owner_;
    PgConnection* conn_;
    std::string sql_;         // as the repository wrote it, for messages
    std::string server_sql_;  // with $N
    std::vector<Param> params_;
    Result result_{nullptr, &PQclear};
    int row_ = -1;
};

class PgConnection final : public ConnectionEngine {
  public:
    PgConnection(const std::string& uri, Connection::Mode mode);
    ~PgConnection() override {
        if (conn_) PQfinish(conn_);
    }
    PgConnection(const PgConnection&) = delete;
    PgConnection& operator=(const PgConnection&) = delete;

    Connection::Dialect dialect() const override { return Connection::Dialect::Postgres; }
    // The server's durability (fsync, synchronous_commit) is the server's configuration.
    void configureForWriting() override {}

    void exec(std::string_view sql) override {
        // The simple query protocol: several statements in one text (the migrations).
        Result r(PQexec(conn_, std::string(sql).c_str()), &PQclear);
        const auto status = PQresultStatus(r.get());
        if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
            throw DbError(fmt::format("database '{}': {} failed: {}", uri_, firstWords(sql),
                                      errorOf(conn_, r.get())),
                          sqliteCodeOf(conn_, r.get()));
        }
        changes_ = std::atoi(PQcmdTuples(r.get()));
    }

    std::unique_ptr<StatementEngine> prepare(const Connection& owner,
                                             std::string_view sql) override {
        return std::make_unique<PgStatement>(owner, *this, sql);
    }

    // lastval(): the value nextval() last gave in this session, which is the identity of
    // the row the last INSERT made (no trigger of ours inserts into a table with identity).
    // The repositories then keep one INSERT text for both engines (no RETURNING).
    std::int64_t lastInsertId() override {
        Result r(PQexec(conn_, "SELECT lastval()"), &PQclear);
        if (PQresultStatus(r.get()) != PGRES_TUPLES_OK || PQntuples(r.get()) != 1) {
            throw DbError(fmt::format("database '{}': the id of the last insert: {}", uri_,
                                      errorOf(conn_, r.get())));
        }
        return std::strtoll(PQgetvalue(r.get(), 0, 0), nullptr, 10);
    }
    int changes() const override { return changes_; }
    bool inTransaction() const override {
        const auto status = PQtransactionStatus(conn_);
        return status == PQTRANS_INTRANS || status == PQTRANS_INERROR || status == PQTRANS_ACTIVE;
    }
    bool fileHasMoved() const override { return false; }
    // An idle connection learns that the server closed it only by reading: the socket is
    // non-blocking inside libpq, so PQconsumeInput takes what is there and returns. Twice:
    // the server's last words (57P01, taken as a notice) first, then the end of the stream.
    bool isLost() override {
        for (int read = 0; read < 2 && PQstatus(conn_) == CONNECTION_OK && !inTransaction();
             ++read) {
            PQconsumeInput(conn_);
        }
        return PQstatus(conn_) == CONNECTION_BAD;
    }
    std::string lastError() const override { return trimmed(PQerrorMessage(conn_)); }
    std::optional<std::string> clientOption(std::string_view keyword) const override {
        std::unique_ptr<PQconninfoOption, decltype(&PQconninfoFree)> options(PQconninfo(conn_),
                                                                             &PQconninfoFree);
        for (const PQconninfoOption* o = options.get(); o && o->keyword; ++o) {
            if (keyword == o->keyword && o->val) return std::string(o->val);
        }
        return std::nullopt;
    }

    PGconn* conn() const { return conn_; }
    const std::string& uri() const { return uri_; }
    void setChanges(int n) { changes_ = n; }

  private:
    PGconn* conn_ = nullptr;
    std::string uri_;
    int changes_ = 0;
};

PgStatement::PgStatement(const Connection& owner, PgConnection& conn, std::string_view sql)
    : owner_(&owner), conn_(&conn), sql_(sql) {
    const RewrittenSql rewritten = rewritePlaceholders(sql);
    server_sql_ = rewritten.sql;
    params_.resize(static_cast<std::size_t>(rewritten.parameter_count));
}

PgStatement::Param& PgStatement::param(int index) {
    if (index < 1 || static_cast<std::size_t>(index) > params_.size()) {
        throw DbError(fmt::format("database '{}': binding parameter {} of '{}', which has {}",
                                  conn_->uri(), index, sql_, params_.size()));
    }
    return params_[static_cast<std::size_t>(index - 1)];
}

bool PgStatement::step() {
    if (!result_) {
        std::vector<Oid> types;
        std::vector<const char*> values;
        std::vector<int> lengths;
        std::vector<int> formats;
        for (const Param& p : params_) {
            types.push_back(p.type);
            values.push_back(p.null ? nullptr : p.value.data());
            lengths.push_back(static_cast<int>(p.value.size()));
            formats.push_back(p.format);
        }
        Result r(PQexecParams(conn_->conn(), server_sql_.c_str(), static_cast<int>(params_.size()),
                              types.data(), values.data(), lengths.data(), formats.data(), 0),
                 &PQclear);
        const auto status = PQresultStatus(r.get());
        if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
            throw DbError(fmt::format("database '{}': running '{}': {}", conn_->uri(), sql_,
                                      errorOf(conn_->conn(), r.get())),
                          sqliteCodeOf(conn_->conn(), r.get()));
        }
        conn_->setChanges(std::atoi(PQcmdTuples(r.get())));
        result_ = std::move(r);
        row_ = -1;
    }
    if (row_ < PQntuples(result_.get())) ++row_;
    return row_ < PQntuples(result_.get());
}

const PGresult* PgStatement::current() const {
    if (!result_ || row_ < 0 || row_ >= PQntuples(result_.get())) {
        throw DbError(
            fmt::format("database '{}': reading a column of '{}' with no row", conn_->uri(), sql_));
    }
    return result_.get();
}

std::int64_t PgStatement::getInt(int column) const {
    const char* text = PQgetvalue(current(), row_, column);
    const char* end = text + std::strlen(text);
    if (std::strcmp(text, "t") == 0) return 1;  // a boolean expression (SQLite's 1 and 0)
    if (std::strcmp(text, "f") == 0) return 0;
    std::int64_t value = 0;
    const auto [ptr, ec] = std::from_chars(text, end, value);
    if (ec == std::errc() && ptr == end) return value;
    return static_cast<std::int64_t>(getDouble(column));  // as SQLite reads a REAL as integer
}

double PgStatement::getDouble(int column) const {
    const char* text = PQgetvalue(current(), row_, column);
    const char* end = text + std::strlen(text);
    double value = 0.0;
    std::from_chars(text, end, value);
    return value;
}

std::vector<std::uint8_t> PgStatement::getBlob(int column) const {
    const PGresult* r = current();
    const char* text = PQgetvalue(r, row_, column);
    const auto size = static_cast<std::size_t>(PQgetlength(r, row_, column));
    if (PQftype(r, column) != kBytea) return std::vector<std::uint8_t>(text, text + size);
    // bytea's text output (bytea_output = hex, the default): "\x" then two digits a byte.
    if (size < 2 || text[0] != '\\' || text[1] != 'x') {
        throw DbError(
            fmt::format("database '{}': '{}': a bytea not in hex output (set "
                        "bytea_output = hex)",
                        conn_->uri(), sql_));
    }
    auto digit = [](char c) -> std::uint8_t {
        return static_cast<std::uint8_t>(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
    };
    std::vector<std::uint8_t> bytes((size - 2) / 2);
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        bytes[i] = static_cast<std::uint8_t>(digit(text[2 + 2 * i]) << 4 | digit(text[3 + 2 * i]));
    }
    return bytes;
}

// A URI that libpq would refuse, or that carries a password, is refused before any
// network: the password would sit in the process list, the shell's history and the GUI's
// settings. libpq's own places for it are ~/.pgpass, PGPASSFILE and PGSERVICEFILE.
void checkServerUri(const std::string& uri) {
    char* error = nullptr;
    PQconninfoOption* options = PQconninfoParse(uri.c_str(), &error);
    if (!options) {
        const std::string reason = error ? trimmed(error) : "libpq is out of memory";
        PQfreemem(error);
        // The URI itself is not repeated: it may hold a password.
        throw DbError(
            fmt::format("the database server URI is malformed: {}; expected "
                        "postgresql://[user@]host[:port]/database[?param=value&...], for example "
                        "postgresql://station@clinic-db/exorehab?sslmode=verify-full",
                        reason));
    }
    bool has_password = false;
    for (const PQconninfoOption* o = options; o->keyword; ++o) {
        // sslpassword: the client key's; a secret as much as the password.
        const bool secret =
            std::strcmp(o->keyword, "password") == 0 || std::strcmp(o->keyword, "sslpassword") == 0;
        if (secret && o->val && *o->val) has_password = true;
    }
    PQconninfoFree(options);
    if (has_password) {
        throw DbError(
            "the database server URI carries a password, which ExoRehab never takes on its "
            "command line or in its settings: remove it from the URI and put it in ~/.pgpass "
            "(or the file PGPASSFILE names, or a service in PGSERVICEFILE)");
    }
}

void ignoreNotice(void*, const char*) {}

// Defaults first, the URI last: libpq keeps the last value of a key word, so whatever the
// URI sets (its own keepalives, a longer timeout) wins. Keepalives and tcp_user_timeout: a
// station that dies (or a server gone) is noticed within 30 s, not the kernel's two hours,
// so that its locks (issue 28) go with it, and a listener's lost connection is seen.
// `start` is PQconnectdbParams (waits) or PQconnectStartParams (does not).
PGconn* connectWith(const std::string& uri, const char* application_name,
                    PGconn* (*start)(const char* const*, const char* const*, int)) {
    checkServerUri(uri);  // well-formed, no password: throws DbError saying what is wrong
    const char* keys[] = {"keepalives",
                          "keepalives_idle",
                          "keepalives_interval",
                          "keepalives_count",
                          "tcp_user_timeout",
                          "connect_timeout",
                          "application_name",
                          "client_encoding",
                          "dbname",
                          nullptr};
    const char* values[] = {"1",    "10",        "5",    "3", "30000", "10", application_name,
                            "UTF8", uri.c_str(), nullptr};
    PGconn* conn = start(keys, values, 1);
    if (!conn) throw DbError("cannot connect to a database server: libpq is out of memory");
    return conn;
}

PgConnection::PgConnection(const std::string& uri, Connection::Mode mode) : uri_(uri) {
    conn_ = connectWith(uri, "exorehab", &PQconnectdbParams);
    if (PQstatus(conn_) != CONNECTION_OK) {
        const std::string reason = trimmed(PQerrorMessage(conn_));
        PQfinish(conn_);
        conn_ = nullptr;
        throw DbError(fmt::format(
            "cannot connect to the database server '{}': {}; check that the server runs and "
            "that the URI names the right host, port, user and database (a password comes from "
            "~/.pgpass, PGPASSFILE or a service in PGSERVICEFILE)",
            uri, reason));
    }
    PQsetNoticeProcessor(conn_, ignoreNotice, nullptr);
    // Doubles read back bit for bit (shortest exact output; PostgreSQL 12 and later).
    exec("SET extra_float_digits = 3");
    exec("SET bytea_output = 'hex'");
    if (mode == Connection::Mode::ReadOnly) exec("SET default_transaction_read_only = on");
}

}  // namespace

std::unique_ptr<ConnectionEngine> openPostgres(const std::string& uri, Connection::Mode mode) {
    return std::make_unique<PgConnection>(uri, mode);
}

pg_conn* startPostgres(const std::string& uri, const char* application_name) {
    return connectWith(uri, application_name, &PQconnectStartParams);
}

}  // namespace exo::db::engine
