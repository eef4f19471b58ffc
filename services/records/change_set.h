#pragma once
// What an edit changed, as the audit trail keeps it: {"field": {"old": .., "new": ..}} for
// every field whose value differs (a creation: old null; a removal: new null).
#include <nlohmann/json.hpp>

#include "db/exercise_repository.h"
#include "db/subject_repository.h"

namespace exo::records {

// Flat {field: value} of every field a therapist sets.
nlohmann::json subjectFields(const db::Subject& s);
nlohmann::json exerciseFields(const db::ExerciseRecord& r);
// The fields of `after` that differ from `before` (either may be null: created, removed).
nlohmann::json changeSet(const nlohmann::json& before, const nlohmann::json& after);

}  // namespace exo::records
