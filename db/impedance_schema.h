#pragma once
// Schema version 8 (issue 21): the session's kind (an ordinary exercise or a passive stretch
// assessment) and the patient's joint impedance fitted from a session's log
// (db/impedance_repository.h). Version 7 is issue 20's.
#include "db/connection.h"

namespace exo::db {

void addSessionKindAndImpedance(Connection& connection);

}  // namespace exo::db
