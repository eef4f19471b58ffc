#include "db/audit_log.h"

#include <array>
#include <utility>

#include <fmt/format.h>
#include <sodium.h>
#include <nlohmann/json.hpp>

#include "db/advisory_locks.h"
#include "db/db_error.h"
#include "db/statement.h"
#include "db/station_name.h"
#include "db/transaction.h"
#include "db/utc_time.h"

namespace exo::db {
namespace {

const std::string kGenesisHash(64, '0');

constexpr const char* kSelect =
    "SELECT id, t_utc, user_id, user_name, action, object_type, object_id, subject_code, "
    "changes, prev_hash, hash, station, clock, hash_format FROM audit ";

// The current UTC time by the server's clock at this moment (not the transaction's start:
// a row appended after waiting for the chain's lock is later than the one before it).
constexpr const char* kServerNowSql =
    R"sql(SELECT to_char(clock_timestamp() AT TIME ZONE 'utc', 'YYYY-MM-DD"T"HH24:MI:SS.MS"Z"'))sql";

AuditRow readRow(const Statement& st) {
    AuditRow r;
    r.id = st.getInt(0);
    r.t_utc = st.getText(1);
    r.user_id = st.getOptionalInt(2);
    r.user_name = st.getText(3);
    r.action = st.getText(4);
    r.object_type = st.getText(5);
    r.object_id = st.getText(6);
    r.subject_code = st.getOptionalText(7);
    r.changes = st.getText(8);
    r.prev_hash = st.getText(9);
    r.hash = st.getText(10);
    r.station = st.getOptionalText(11);
    r.clock = st.getText(12);
    r.hash_format = static_cast<int>(st.getInt(13));
    return r;
}

std::string hex(const unsigned char* bytes, std::size_t n) {
    std::string out;
    out.reserve(2 * n);
    for (std::size_t i = 0; i < n; ++i) out += fmt::format("{:02x}", bytes[i]);
    return out;
}

}  // namespace

AuditRecord auditRecord(const AuditUser& user, std::string action, std::string object_type,
                        std::string object_id) {
    AuditRecord r;
    r.user_id = user.id;
    r.user_name = user.name;
    r.action = std::move(action);
    r.object_type = std::move(object_type);
    r.object_id = std::move(object_id);
    return r;
}

namespace audit {

std::string rowHash(const AuditRow& row) {
    // Every field but the hash, in a fixed order, as one JSON array: unambiguous (no field
    // can run into the next) and NULL stays distinct from "". Format 2 puts its number
    // first, then the station and the clock; format 1 is the array rows had before.
    nlohmann::json content = nlohmann::json::array();
    if (row.hash_format >= 2) {
        content.push_back(row.hash_format);
        content.push_back(row.station ? nlohmann::json(*row.station) : nlohmann::json());
        content.push_back(row.clock);
    }
    const nlohmann::json fields = {
        row.id,
        row.t_utc,
        row.user_id ? nlohmann::json(*row.user_id) : nlohmann::json(),
        row.user_name,
        row.action,
        row.object_type,
        row.object_id,
        row.subject_code ? nlohmann::json(*row.subject_code) : nlohmann::json(),
        row.changes,
        row.prev_hash};
    for (const nlohmann::json& field : fields) content.push_back(field);
    const std::string text = content.dump();
    std::array<unsigned char, crypto_hash_sha256_BYTES> digest{};
    crypto_hash_sha256(digest.data(), reinterpret_cast<const unsigned char*>(text.data()),
                       text.size());
    return hex(digest.data(), digest.size());
}

std::int64_t append(Connection& c, const AuditRecord& record) {
    if (!nlohmann::json::accept(record.changes)) {
        throw DbError(fmt::format("audit '{}': its changes are not JSON", record.action));
    }
    // Reading the head and writing after it must not interleave with another connection.
    std::optional<Transaction> own;
    if (!c.inTransaction()) own.emplace(c);
    // Held to the transaction's end: another station's row waits here, then reads the head
    // this one leaves. (SQLite's BEGIN IMMEDIATE already holds the file's write lock.)
    if (c.isServer()) {
        c.prepare("SELECT pg_advisory_xact_lock(CAST(? AS INTEGER), 0)")
            .bind(1, static_cast<std::int64_t>(AdvisoryLock::AuditChain))
            .step();
    }
    AuditRow row;
    {
        Statement head = c.prepare("SELECT last_id, hash FROM audit_head WHERE id = 1");
        if (!head.step()) throw DbError("the audit trail has no head row (audit_head)");
        row.id = head.getInt(0) + 1;
        row.prev_hash = head.getText(1);
    }
    if (record.at) {
        row.t_utc = isoUtc(*record.at);
    } else if (c.isServer()) {
        Statement now = c.prepare(kServerNowSql);
        now.step();
        row.t_utc = now.getText(0);
        row.clock = "server";
    } else {
        row.t_utc = isoUtc(std::chrono::system_clock::now());
    }
    row.station = record.station.value_or(stationName());
    row.hash_format = kAuditHashFormat;
    row.user_id = record.user_id;
    row.user_name = record.user_name;
    row.action = record.action;
    row.object_type = record.object_type;
    row.object_id = record.object_id;
    row.subject_code = record.subject_code;
    row.changes = record.changes;
    row.hash = rowHash(row);
    c.prepare(
         "INSERT INTO audit (id, t_utc, user_id, user_name, action, object_type, object_id, "
         "subject_code, changes, prev_hash, hash, station, clock, hash_format) "
         "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
        .bind(1, row.id)
        .bind(2, row.t_utc)
        .bind(3, row.user_id)
        .bind(4, row.user_name)
        .bind(5, row.action)
        .bind(6, row.object_type)
        .bind(7, row.object_id)
        .bind(8, row.subject_code)
        .bind(9, row.changes)
        .bind(10, row.prev_hash)
        .bind(11, row.hash)
        .bind(12, row.station)
        .bind(13, row.clock)
        .bind(14, row.hash_format)
        .run();
    c.noteAuditAppended();
    if (own) own->commit();
    return row.id;
}

AuditVerification verify(Connection& c) {
    AuditVerification v;
    std::string prev_hash = kGenesisHash;
    std::int64_t last_id = 0;
    Statement st = c.prepare(std::string(kSelect) + "ORDER BY id");
    while (st.step()) {
        const AuditRow row = readRow(st);
        ++v.rows_checked;
        const auto fail = [&](const std::string& what) {
            v.ok = false;
            v.bad_row = row.id;
            v.problem = fmt::format("row {}: {}", row.id, what);
        };
        if (row.prev_hash != prev_hash) {
            fail(last_id == 0 ? "it should be the first row, but its previous hash is not the "
                                "chain's start: rows before it were removed"
                              : fmt::format("its previous hash is not row {}'s hash: a row "
                                            "between them was removed or row {} was changed",
                                            last_id, last_id));
            return v;
        }
        if (audit::rowHash(row) != row.hash) {
            fail("its content does not match its hash: the row was changed");
            return v;
        }
        prev_hash = row.hash;
        last_id = row.id;
    }
    Statement head = c.prepare("SELECT last_id, hash FROM audit_head WHERE id = 1");
    if (!head.step()) {
        v.ok = false;
        v.problem = "the chain's head (table audit_head) is missing";
        return v;
    }
    const std::int64_t head_id = head.getInt(0);
    const std::string head_hash = head.getText(1);
    if (head_id > last_id) {
        v.ok = false;
        v.problem = last_id == 0 ? fmt::format(
                                       "the trail is empty but its head names row {}: "
                                       "every row was removed",
                                       head_id)
                                 : fmt::format(
                                       "the chain ends at row {} but its head names "
                                       "row {}: the last rows were removed",
                                       last_id, head_id);
    } else if (head_id != last_id || head_hash != prev_hash) {
        v.ok = false;
        v.bad_row = last_id;
        v.problem = fmt::format(
            "row {}: the chain's head (row {}, table audit_head) does not "
            "match the last row",
            last_id, head_id);
    }
    return v;
}

std::vector<AuditRow> list(Connection& c, const AuditFilter& filter) {
    // CAST: PostgreSQL cannot tell the type of a parameter that is only tested for NULL.
    Statement st = c.prepare(std::string(kSelect) +
                             "WHERE (CAST(?1 AS TEXT) IS NULL OR subject_code = ?1) AND "
                             "(CAST(?2 AS TEXT) IS NULL OR user_name = ?2) AND "
                             "(CAST(?3 AS TEXT) IS NULL OR t_utc >= ?3) ORDER BY id");
    st.bind(1, filter.subject_code).bind(2, filter.user_name).bind(3, filter.since);
    std::vector<AuditRow> out;
    while (st.step()) out.push_back(readRow(st));
    return out;
}

}  // namespace audit
}  // namespace exo::db
