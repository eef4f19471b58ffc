#include "services/records/exercise_records.h"

#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/transaction.h"
#include "services/accounts/permission_denied.h"
#include "services/records/change_set.h"

namespace exo::records {
namespace {

void record(db::Connection& c, const accounts::Actor& actor, const char* action,
            const std::string& name, const nlohmann::json& changes) {
    db::AuditRecord r =
        db::auditRecord(accounts::auditUser(actor), action, db::audit_object::kExercise, name);
    r.changes = changes.dump();
    db::audit::append(c, r);
}

}  // namespace

std::int64_t ExerciseRecords::add(const db::ExerciseRecord& r,
                                  const std::array<JointLimits, kJoints>& device_limits) {
    accounts::require(actor_, accounts::Permission::EditExercises);
    db::Transaction tx(c_);
    const std::int64_t id = db::ExerciseRepository(c_).add(r, device_limits);
    record(c_, actor_, db::audit_action::kExerciseCreate, r.exercise.name,
           changeSet(nullptr, exerciseFields(r)));
    tx.commit();
    return id;
}

void ExerciseRecords::remove(const std::string& name) {
    accounts::require(actor_, accounts::Permission::EditExercises);
    db::Transaction tx(c_);
    db::ExerciseRepository repo(c_);
    const db::ExerciseRecord before = repo.getByName(name);
    repo.remove(name);
    record(c_, actor_, db::audit_action::kExerciseRemove, name,
           changeSet(exerciseFields(before), nullptr));
    tx.commit();
}

}  // namespace exo::records
