#include "services/records/session_records.h"

#include <nlohmann/json.hpp>

#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/session_repository.h"
#include "db/transaction.h"
#include "services/accounts/permission_denied.h"
#include "services/session/session_export.h"

namespace exo::records {
namespace {

namespace action = db::audit_action;
using accounts::Permission;

db::AuditRecord sessionRecord(db::Connection& c, const db::AuditUser& who, const char* what,
                              std::int64_t session_id, nlohmann::json changes) {
    db::AuditRecord r =
        db::auditRecord(who, what, db::audit_object::kSession, std::to_string(session_id));
    if (const auto s = db::SessionRepository(c).find(session_id)) r.subject_code = s->subject_code;
    r.changes = changes.dump();
    return r;
}

db::AuditRecord sessionRecord(db::Connection& c, const accounts::Actor& actor, const char* what,
                              std::int64_t session_id, nlohmann::json changes) {
    return sessionRecord(c, accounts::auditUser(actor), what, session_id, std::move(changes));
}

}  // namespace

void setSessionNote(db::Connection& c, const accounts::Actor& actor, std::int64_t session_id,
                    const std::string& text) {
    accounts::require(actor, Permission::WriteNotes);
    db::Transaction tx(c);
    db::SessionRepository sessions(c);
    const std::string before = sessions.get(session_id).note;
    sessions.setNote(session_id, text);
    db::audit::append(c, sessionRecord(c, actor, action::kSessionNote, session_id,
                                       {{"note", {{"old", before}, {"new", text}}}}));
    tx.commit();
}

std::int64_t exportSessionCsv(db::Database& database, const accounts::Actor& actor,
                              std::int64_t session_id, const std::string& path) {
    accounts::require(actor, Permission::Export);
    const std::int64_t rows = services::exportSessionCsv(database, session_id, path);
    db::audit::append(database.connection(),
                      sessionRecord(database.connection(), actor, action::kExportCsv, session_id,
                                    {{"path", path}, {"rows", rows}}));
    return rows;
}

void exportSessionJson(db::Database& database, const accounts::Actor& actor,
                       std::int64_t session_id, const std::string& path) {
    accounts::require(actor, Permission::Export);
    services::exportSessionJson(database, session_id, path);
    db::audit::append(database.connection(),
                      sessionRecord(database.connection(), actor, action::kExportJson, session_id,
                                    {{"path", path}}));
}

void requireExport(const accounts::Actor& actor) { accounts::require(actor, Permission::Export); }

void recordReportExport(db::Connection& c, const accounts::Actor& actor, const ReportExport& r) {
    requireExport(actor);
    db::AuditRecord record;
    if (r.session_id) {
        record = sessionRecord(c, actor, action::kExportPdf, *r.session_id, {{"path", r.path}});
    } else {
        record = db::auditRecord(accounts::auditUser(actor), action::kExportPdf,
                                 db::audit_object::kReport, r.subject_code.value_or(""));
        record.subject_code = r.subject_code;
        record.changes = nlohmann::json{{"path", r.path}, {"report", "progress"}}.dump();
    }
    db::audit::append(c, record);
}

db::RescueImport importRescue(db::Database& database, const accounts::Actor& actor,
                              const std::string& rescue_path,
                              const std::array<JointLimits, kJoints>& device_limits) {
    accounts::require(actor, Permission::RunSession);
    return importRescueAs(database.connection(), accounts::auditUser(actor), rescue_path,
                          device_limits);
}

db::RescueImport importRescueAs(db::Connection& c, const db::AuditUser& who,
                                const std::string& rescue_path,
                                const std::array<JointLimits, kJoints>& device_limits) {
    db::Transaction tx(c);
    db::RescueImport r = db::importRescue(c, rescue_path, device_limits);
    db::audit::append(c, sessionRecord(c, who, action::kRescueImport, r.session_id,
                                       {{"path", rescue_path},
                                        {"lost_session_id", r.lost_session_id},
                                        {"samples", r.samples},
                                        {"closed_in_place", r.closed_in_place},
                                        {"subject_created", r.subject_created},
                                        {"exercise_created", r.exercise_created},
                                        {"run_by", r.run_by},
                                        {"run_by_found", r.run_by_found}}));
    tx.commit();
    return r;
}

void recordConfigChange(db::Connection& c, const accounts::Actor& actor, const std::string& path,
                        const std::string& old_text, const std::string& new_text) {
    accounts::require(actor, Permission::ChangeConfig);
    db::AuditRecord r = db::auditRecord(accounts::auditUser(actor), action::kConfigChange,
                                        db::audit_object::kConfig, path);
    r.changes = nlohmann::json{{"text", {{"old", old_text}, {"new", new_text}}}}.dump();
    db::audit::append(c, r);
}

}  // namespace exo::records
