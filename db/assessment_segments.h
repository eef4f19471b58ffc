#pragma once
// An assessment's segments as it ran them (schema 12): what the estimate of a stored
// assessment times each joint's stretches by. An assessment stored before has none: it ran
// all of its plan, which its options and range give again.
#include <cstdint>
#include <vector>

#include "core/exercise/assessment_protocol.h"
#include "db/connection.h"

namespace exo::db {

// Within the caller's transaction (or its own statement); replaces what the session had.
void saveAssessmentSegments(Connection& c, std::int64_t session_id,
                            const std::vector<AssessmentSegment>& segments);
std::vector<AssessmentSegment> loadAssessmentSegments(Connection& c, std::int64_t session_id);

}  // namespace exo::db
