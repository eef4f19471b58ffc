#pragma once
// Schema 12: the assessment stopped at the patient's end-feel. Each assessment's segments as
// it ran them (where each stretch ended and why: the estimate of a stored assessment reads
// them, since they depend on the patient), each joint's passive range of motion at its end-feel
// torque, and the resistance behind NotFittedCode::TooStiff.
#include "db/connection.h"

namespace exo::db {

void addEndFeelRangeAndSegments(Connection& c);

}  // namespace exo::db
