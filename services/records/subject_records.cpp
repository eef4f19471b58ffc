#include "services/records/subject_records.h"

#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/transaction.h"
#include "services/accounts/permission_denied.h"
#include "services/records/change_set.h"

namespace exo::records {
namespace {

void record(db::Connection& c, const accounts::Actor& actor, const char* action,
            const std::string& code, const nlohmann::json& changes) {
    db::AuditRecord r =
        db::auditRecord(accounts::auditUser(actor), action, db::audit_object::kSubject, code);
    r.subject_code = code;
    r.changes = changes.dump();
    db::audit::append(c, r);
}

}  // namespace

std::int64_t SubjectRecords::add(const db::Subject& s,
                                 const std::array<JointLimits, kJoints>& device_limits) {
    accounts::require(actor_, accounts::Permission::EditSubjects);
    db::Transaction tx(c_);
    const std::int64_t id = db::SubjectRepository(c_).add(s, device_limits);
    record(c_, actor_, db::audit_action::kSubjectCreate, s.code,
           changeSet(nullptr, subjectFields(s)));
    tx.commit();
    return id;
}

void SubjectRecords::update(const db::Subject& s,
                            const std::array<JointLimits, kJoints>& device_limits) {
    accounts::require(actor_, accounts::Permission::EditSubjects);
    db::Transaction tx(c_);
    db::SubjectRepository repo(c_);
    const db::Subject before = repo.getByCode(s.code);
    repo.update(s, device_limits);
    // The stored row, so that the trail shows what was kept (code, archived) as it is.
    record(c_, actor_, db::audit_action::kSubjectEdit, s.code,
           changeSet(subjectFields(before), subjectFields(repo.getByCode(s.code))));
    tx.commit();
}

void SubjectRecords::setArchived(const std::string& code, bool archived) {
    accounts::require(actor_, accounts::Permission::ArchiveSubjects);
    db::Transaction tx(c_);
    db::SubjectRepository repo(c_);
    const bool was = repo.getByCode(code).archived;
    repo.setArchived(code, archived);
    record(c_, actor_,
           archived ? db::audit_action::kSubjectArchive : db::audit_action::kSubjectUnarchive, code,
           {{"archived", {{"old", was}, {"new", archived}}}});
    tx.commit();
}

void SubjectRecords::remove(const std::string& code) {
    accounts::require(actor_, accounts::Permission::EditSubjects);
    db::Transaction tx(c_);
    db::SubjectRepository repo(c_);
    const db::Subject before = repo.getByCode(code);
    repo.remove(code);
    record(c_, actor_, db::audit_action::kSubjectRemove, code,
           changeSet(subjectFields(before), nullptr));
    tx.commit();
}

}  // namespace exo::records
