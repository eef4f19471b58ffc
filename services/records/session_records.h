#pragma once
// What an actor does with recorded sessions besides running them (the session service
// records those): the note, every export (CSV, JSON, report PDF), a rescue file's import,
// and a configuration change. Each checks the permission and leaves its audit row.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/model/plant_params.h"
#include "db/database.h"
#include "db/rescue_import.h"
#include "services/accounts/actor.h"

namespace exo::records {

// The therapist's note (old and new text in the trail). Throws as SessionRepository::setNote,
// plus PermissionDenied.
void setSessionNote(db::Connection& c, const accounts::Actor& actor, std::int64_t session_id,
                    const std::string& text);

// services::exportSessionCsv / exportSessionJson, recorded with the file written.
std::int64_t exportSessionCsv(db::Database& database, const accounts::Actor& actor,
                              std::int64_t session_id, const std::string& path);
void exportSessionJson(db::Database& database, const accounts::Actor& actor,
                       std::int64_t session_id, const std::string& path);

// What a PDF report covers: one session, or a subject's progress.
struct ReportExport {
    std::optional<std::int64_t> session_id;
    std::optional<std::string> subject_code;
    std::string path;
};
// Checks the permission before the report is drawn (the drawing is in ui/report).
void requireExport(const accounts::Actor& actor);
// Records a report PDF once it is written.
void recordReportExport(db::Connection& c, const accounts::Actor& actor, const ReportExport& r);

// db::importRescue, recorded in the same transaction.
db::RescueImport importRescue(db::Database& database, const accounts::Actor& actor,
                              const std::string& rescue_path,
                              const std::array<JointLimits, kJoints>& device_limits);
// The same without a permission check, for the station's own rescue of a session on a server
// that went away (pending_rescues.h): `who` ran that session, or is logged in now.
db::RescueImport importRescueAs(db::Connection& c, const db::AuditUser& who,
                                const std::string& rescue_path,
                                const std::array<JointLimits, kJoints>& device_limits);

// A change of the safety and device configuration file (its path, old and new text).
// Throws PermissionDenied for a therapist.
void recordConfigChange(db::Connection& c, const accounts::Actor& actor, const std::string& path,
                        const std::string& old_text, const std::string& new_text);

}  // namespace exo::records
