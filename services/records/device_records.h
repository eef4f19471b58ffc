#pragma once
// A device's commissioning, recorded (db/commissioning_repository.h) with its audit row in one
// transaction. A routine homing after the drives' power-on (the drives of the station's last good
// record) needs a therapist's RunSession; a first commissioning, or other drives, needs the
// administrator (ChangeConfig): it decides which drives the station's sessions accept.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "db/connection.h"
#include "services/accounts/actor.h"
#include "services/device/commissioning.h"

namespace exo::records {

// Before the homing runs: refuses (accounts::PermissionDenied) a therapist when the station has
// no good record for `backend` yet.
void requireCommissioning(db::Connection& c, const accounts::Actor& actor,
                          const std::string& station, const std::string& backend);

// Stores the record; refuses (PermissionDenied) a therapist whose homing found other drives
// than the last good record's. `confirmation`: how the user said nobody was in the device.
std::int64_t recordCommissioning(db::Connection& c, const accounts::Actor& actor,
                                 const std::string& station, const std::string& backend,
                                 const services::CommissioningRecord& record,
                                 const std::string& confirmation);

}  // namespace exo::records
