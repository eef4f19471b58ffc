#include "services/records/device_records.h"

#include <nlohmann/json.hpp>

#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/commissioning_repository.h"
#include "db/transaction.h"
#include "services/accounts/permission_denied.h"

namespace exo::records {
namespace {

std::array<std::uint32_t, kJoints> serialsOf(const services::CommissioningRecord& record) {
    std::array<std::uint32_t, kJoints> serials{};
    for (int j = 0; j < kJoints; ++j) {
        if (record.joints[j]) serials[j] = record.joints[j]->identity.serial_number;
    }
    return serials;
}

}  // namespace

void requireCommissioning(db::Connection& c, const accounts::Actor& actor,
                          const std::string& station, const std::string& backend) {
    if (db::CommissioningRepository(c).latestGood(station, backend)) {
        accounts::require(actor, accounts::Permission::RunSession);
    } else {
        accounts::require(actor, accounts::Permission::ChangeConfig);
    }
}

std::int64_t recordCommissioning(db::Connection& c, const accounts::Actor& actor,
                                 const std::string& station, const std::string& backend,
                                 const services::CommissioningRecord& record,
                                 const std::string& confirmation) {
    db::Transaction tx(c);
    db::CommissioningRepository repository(c);
    const auto serials = serialsOf(record);
    const auto last = repository.latestGood(station, backend);
    const bool same_drives =
        last && last->shoulder_serial == serials[0] && last->elbow_serial == serials[1];
    accounts::require(
        actor, same_drives ? accounts::Permission::RunSession : accounts::Permission::ChangeConfig);
    db::CommissioningRow row;
    row.station = station;
    row.backend = backend;
    row.user_id = accounts::auditUser(actor).id;
    row.ok = record.ok;
    row.outcome = record.outcome;
    row.no_patient_confirmed = confirmation;
    row.shoulder_serial = serials[0];
    row.elbow_serial = serials[1];
    row.record_json = record.toJson().dump();
    const std::int64_t id = repository.insert(row);
    db::AuditRecord audit =
        db::auditRecord(accounts::auditUser(actor), db::audit_action::kDeviceCommission,
                        db::audit_object::kDevice, std::to_string(id));
    audit.changes = nlohmann::json{
        {"station", station},
        {"backend", backend},
        {"outcome", record.outcome},
        {"serials", {serials[0], serials[1]}},
        {"no_patient_confirmed", confirmation},
        {"new_drives",
         !same_drives}}.dump();
    db::audit::append(c, audit);
    tx.commit();
    return id;
}

}  // namespace exo::records
