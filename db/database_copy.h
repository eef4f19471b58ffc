#pragma once
// `db copy`: a station's SQLite file moved into a clinic server, in one server transaction.
// Exercises (by name), accounts (by user name) and subjects (by code) are merged: an
// identical row on the server is used, a different one refused (the copy then writes
// nothing), naming both rows' differing fields. Sessions, their log chunks (as they are:
// layout and bytes unchanged), events, impedance and assessment segments, learned weights,
// commissioning records and station checks get new ids on the server. The file's audit rows
// are appended to the server's chain in order, with their own times (clock 'station') and
// stations, then one row (database.copy) records the copy and the file's chain's verdict.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "db/audit_log.h"
#include "db/audit_user.h"
#include "db/database.h"

namespace exo::db {

struct DatabaseCopy {
    std::string from;
    int source_schema_version = 0;
    // Rows written on the server, by table ("session": 3); "merged ..." for rows the server
    // already had ("merged subject": 1).
    std::map<std::string, std::int64_t> rows;
    std::int64_t samples = 0;  // the log's samples copied
    std::string station;       // whom the file's rows without a station are attributed to
    AuditVerification source_chain;
    std::string source_head;  // "audit head: row N, sha256 ..."
    // The file's identity, kept in the verdict row: "row 1, sha256 ..." of its chain (empty:
    // a file with no audit row, which nothing tells apart from another).
    std::string source_first_row;
    std::int64_t verdict_row = 0;  // the database.copy row on the server
    // Learned weights whose version was taken on the server: "subject S01, kind k: 1 -> 3".
    std::vector<std::string> renumbered_weights;
};

// The checks copyDatabase makes of `from` before it writes anything (so that a command can
// refuse a bad file before it connects to the server): throws ValidationError as it does.
void checkCopySource(const std::string& from);

// Throws ValidationError when `from` is missing, not an ExoRehab database file, newer than
// this build, fails SQLite's integrity check or has a running session, when `to` is not a
// server, when the server has a database.copy row of the file at its current audit head
// (copied before: its sessions would be there twice), or when a merged row clashes (nothing
// is written then); DbError when the server cannot take it. A source chain that does not
// verify is copied, and the verdict says so.
DatabaseCopy copyDatabase(const std::string& from, Database& to, const AuditUser& by);

}  // namespace exo::db
