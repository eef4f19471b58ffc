#pragma once
// A rescue file: a session kept outside a database file that was removed or replaced while
// it ran. A standalone SQLite file (0600, application_id "EXRS") beside where the database
// was, holding the subject, the session's snapshots and end, its log chunks and events and
// the weights it learned; `exorehab-cli db import-rescue` brings it back (rescue_import.h).
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/runtime/session_types.h"
#include "db/connection.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"

namespace exo::db {

inline constexpr std::int32_t kRescueApplicationId = 0x45585253;  // "EXRS"
inline constexpr int kRescueFormatVersion = 1;

// What a rescue file says about its session before the log.
struct RescueHeader {
    Subject subject;
    SessionStart start;  // its subject, exercise and weight ids are the lost file's
    std::string database_path;
    std::int64_t session_id = 0;  // in the lost file
    std::string user_name;        // who ran it (an import attributes it to that account)
};

// Where a station keeps its rescue files of sessions on a server: appDataDir()/rescue (made,
// 0700, on first use).
std::string serverRescueFolder();

// "<database>.rescue-<session id>-<UTC time>.sqlite", beside the database; for a server URI,
// in the station's data folder: appDataDir()/rescue/<the URI as a file name>.rescue-....
std::string rescuePathFor(const std::string& database_path, std::int64_t session_id);

class RescueFile {
  public:
    // Creates the file (0600; refuses one that exists) with its tables and the header.
    // Throws DbError naming the file.
    RescueFile(const std::string& path, const RescueHeader& header, std::string_view reason);

    // The session's chunks and events already committed through `from` (a connection to the
    // file that moved: the inode stays readable while it is open).
    void copyCommitted(Connection& from, std::int64_t session_id);
    // One transaction: a chunk of samples (may be empty) and the events that came with it.
    void append(std::span<const TelemetrySample> samples, std::span<const SessionEvent> events);
    void finish(const SessionEnd& end);
    void saveWeights(std::string_view controller_kind, const std::vector<std::uint8_t>& blob);

    const std::string& path() const { return c_.path(); }
    std::int64_t chunks() const { return chunks_; }
    std::int64_t samples() const { return samples_; }

  private:
    Connection c_;
    std::int64_t chunks_ = 0;
    std::int64_t samples_ = 0;
    std::int64_t next_seq_ = 0;
};

}  // namespace exo::db
