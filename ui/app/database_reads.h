#pragma once
// Every read the Subjects and Exercises pages make, in one place, as plain values:
// they are short today (a few subjects, a few sessions) and run on the GUI thread on
// open and refresh; a worker can take them over without the pages changing.
#include <cstdint>
#include <vector>

#include "db/database.h"
#include "db/exercise_repository.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "db/weights_repository.h"

namespace exo::ui {

struct SubjectHistory {
    std::vector<db::SessionRecord> sessions;  // newest first
    std::vector<db::WeightsRecord> weights;   // newest first
};

class DatabaseReads {
  public:
    explicit DatabaseReads(db::Database& database) : database_(database) {}

    std::vector<db::Subject> subjects(bool include_archived) const;
    SubjectHistory history(std::int64_t subject_id) const;
    std::vector<db::ExerciseRecord> exercises() const;

  private:
    db::Database& database_;
};

}  // namespace exo::ui
