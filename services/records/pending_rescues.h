#pragma once
// A station's rescue files of sessions on a clinic server that went away while they ran
// (issue 28 item 5): the session went on into a file in the station's data folder
// (db::serverRescueFolder), kept there until the server is back, then imported by itself:
// right after such a session, before the next one starts, and when the GUI's connection comes
// back. Only a finished rescue is taken (its end written): one still being written belongs to
// a session that runs; one whose process died before its end waits for `db import-rescue`.
// An imported file moves to rescue/imported/: the application never deletes health data.
#include <optional>
#include <string>
#include <vector>

#include "core/model/plant_params.h"
#include "db/audit_user.h"
#include "db/database.h"
#include "db/rescue_import.h"

namespace exo::records {

struct PendingImport {
    std::string path;  // where the file was
    std::optional<db::RescueImport> imported;
    std::string moved_to;  // where it is now (rescue/imported/...), when imported
    std::string error;     // why not, when not (it stays where it was)
};

// The finished rescue files of sessions on this server (the URI each was written for), oldest
// first. None for a file database, whose rescues sit beside it.
std::vector<std::string> pendingRescues(const std::string& database_uri);

// Imports each pending rescue into the server as `who` (who ran the session, or who is logged
// in), one transaction each; a file that fails stays, with why. Never throws for one file.
// Two importers of one station (a session's end, the GUI's reconnection) never take the
// same file: each holds it (flock) while it imports.
std::vector<PendingImport> importPendingRescues(db::Connection& server, const db::AuditUser& who,
                                                const std::array<JointLimits, kJoints>& limits);

}  // namespace exo::records
