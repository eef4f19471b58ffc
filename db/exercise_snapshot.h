#pragma once
// The exercise a session ran, as YAML text kept in its row: the `exercise:` map of the
// exercise file format (core/config/exercise_file.h) plus `ramp_in` and `notes`.
// Numbers with 17 significant digits, so the snapshot reads back bit for bit.
#include <string>

#include "db/exercise_repository.h"

namespace exo::db {

std::string exerciseSnapshotYaml(const ExerciseRecord& record);
// Throws ConfigError when the text is not such a snapshot.
ExerciseRecord exerciseFromSnapshotYaml(const std::string& text);

}  // namespace exo::db
