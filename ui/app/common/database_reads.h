#pragma once
// Every read the pages make, in one place, as plain values. They run on the database
// worker's thread (database_worker.h) over its connection, never on the GUI thread.
#include <cstdint>
#include <vector>

#include "db/connection.h"
#include "db/exercise_repository.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "db/weights_repository.h"

namespace exo::ui {

struct SessionList {
    std::vector<db::SessionRecord> sessions;
    std::vector<db::Subject> subjects;  // archived included: their sessions stay listed
};

struct SubjectHistory {
    std::vector<db::SessionRecord> sessions;  // newest first
    std::vector<db::WeightsRecord> weights;   // newest first
};

class DatabaseReads {
  public:
    explicit DatabaseReads(db::Connection& connection) : connection_(connection) {}

    std::vector<db::Subject> subjects(bool include_archived) const;
    // One subject's sessions (one indexed query) and learned weights.
    SubjectHistory history(std::int64_t subject_id) const;
    // Every session, oldest first (the History page).
    std::vector<db::SessionRecord> sessions() const;
    std::vector<db::ExerciseRecord> exercises() const;

  private:
    db::Connection& connection_;
};

}  // namespace exo::ui
