#pragma once
// Bringing a rescue file (rescue_file.h) back into a database: the subject and the exercise
// found by code and name (or created from the rescue file), the session as a new session
// with its log, events and end, and its learned weights as the subject's next version. A
// server's session whose rescue this is (the server went away before it was closed) is
// closed in place instead.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/model/plant_params.h"
#include "db/database.h"

namespace exo::db {

struct RescueImport {
    std::int64_t session_id = 0;  // the new session, in the database
    // The rescue's session was still in the database (a server that went away before the
    // session was closed): closed where it is, with its committed log, no new session made.
    bool closed_in_place = false;
    std::int64_t lost_session_id = 0;
    std::string subject_code;
    bool subject_created = false;
    std::string exercise_name;
    bool exercise_created = false;
    std::int64_t chunks = 0;
    std::int64_t samples = 0;
    std::int64_t events = 0;
    std::string status;
    std::optional<int> weights_version;  // the learned weights, stored as this version
    std::string weights_refused;         // why they were not stored, when they were not
    // Who ran it, as the rescue file says (empty: a file from before accounts); the session is
    // theirs when the database has that account, else the "before accounts" user's.
    std::string run_by;
    bool run_by_found = false;
};

// Opens a rescue file read-only. Throws ValidationError when `path` is missing, not a rescue
// file (saying what a rescue file is) or of a newer format.
Connection openRescueFile(const std::string& path);

// Throws ValidationError when `rescue_path` is missing or not a rescue file (saying what a
// rescue file is), DbError when the database cannot take it.
RescueImport importRescue(Database& database, const std::string& rescue_path,
                          const std::array<JointLimits, kJoints>& device_limits);
// The same on an open connection to the database (a worker thread's).
RescueImport importRescue(Connection& database, const std::string& rescue_path,
                          const std::array<JointLimits, kJoints>& device_limits);

}  // namespace exo::db
