#pragma once
// The audit trail (schema 7): an append-only table, one row per recorded action, each row
// carrying a SHA-256 over its content and the previous row's hash, so that an edited,
// removed or inserted row breaks the chain. Triggers refuse UPDATE and DELETE. The head
// (the last row's id and hash) is also kept in the one-row table audit_head, moved by a
// trigger in the same statement as each insert: a file whose last rows were removed no
// longer ends where its head says. (In the file rather than beside it: it is committed
// with the row, so a crash cannot leave it out of step, and it travels with every copy
// and backup of the file.) Someone who rewrites the whole file with its hashes can still
// forge it: no key is involved; what this catches is any edit of recorded history (and,
// against heads witnessed elsewhere, db/audit_witness.h, a rewrite after them).
// On a clinic server (schema 14) several stations append to one chain: the head is read
// under a transaction-scoped advisory lock, so two stations never chain after one head;
// times come from the server's clock; each row names its station.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/audit_user.h"
#include "db/connection.h"

namespace exo::db {

struct AuditRecord {
    std::optional<std::int64_t> user_id;  // none: no such account (a failed login's name)
    std::string user_name;
    std::string action;  // db/audit_actions.h
    std::string object_type;
    std::string object_id;
    std::optional<std::string> subject_code;  // the subject the action concerns, if any
    std::string changes = "{}";  // JSON object: {"field": {"old": .., "new": ..}} for edits
    // When it happened, by this station's clock (a rescue imported later, a login's
    // moment); none: now, by the server's clock on a server.
    std::optional<std::chrono::system_clock::time_point> at;
    // The station that did it; none: this one (db::stationName()).
    std::optional<std::string> station;
};

// A record by `user`.
AuditRecord auditRecord(const AuditUser& user, std::string action, std::string object_type,
                        std::string object_id);

struct AuditRow {
    std::int64_t id = 0;
    std::string t_utc;  // ISO-8601, ms, Z
    std::optional<std::int64_t> user_id;
    std::string user_name;
    std::string action;
    std::string object_type;
    std::string object_id;
    std::optional<std::string> subject_code;
    std::string changes;
    std::string prev_hash;  // hex; the first row's is 64 zeros
    std::string hash;       // hex SHA-256
    // Schema 14: none on older rows.
    std::optional<std::string> station;
    std::string clock = "station";  // whose clock gave t_utc: "station" or "server"
    int hash_format = 1;            // 1: rows before schema 14; 2: station and clock hashed too
};

// The format new rows are hashed with.
inline constexpr int kAuditHashFormat = 2;

struct AuditVerification {
    bool ok = true;
    std::int64_t rows_checked = 0;
    std::optional<std::int64_t> bad_row;  // the first row that does not match; none: the
                                          // fault is at the end (rows removed) or the head
    std::string problem;                  // "row 17: its content does not match its hash (edited)"
};

struct AuditFilter {
    std::optional<std::string> subject_code;
    std::optional<std::string> user_name;
    std::optional<std::string> since;  // ISO-8601 date or date-time, UTC: rows at or after
};

namespace audit {

// The hash every row carries: SHA-256 over its content and prev_hash, as lower-case hex, in
// the row's hash_format (so rows hashed before schema 14 still verify).
std::string rowHash(const AuditRow& row);
// Appends one row at the end of the chain; returns its id. Inside the caller's transaction
// when there is one (so the row commits or rolls back with the action), else in its own.
std::int64_t append(Connection& c, const AuditRecord& record);
// Walks the chain from the first row: each row's hash, each prev_hash, and the head.
AuditVerification verify(Connection& c);
// Rows matching every given filter, oldest first.
std::vector<AuditRow> list(Connection& c, const AuditFilter& filter = {});

}  // namespace audit

}  // namespace exo::db
