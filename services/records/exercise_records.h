#pragma once
// Exercises, as an actor creates them (and undoes a creation): permission, change and audit
// row in one transaction. Reads: db::ExerciseRepository.
#include <array>
#include <cstdint>
#include <string>

#include "core/model/plant_params.h"
#include "db/connection.h"
#include "db/exercise_repository.h"
#include "services/accounts/actor.h"

namespace exo::records {

class ExerciseRecords {
  public:
    ExerciseRecords(db::Connection& connection, accounts::Actor actor)
        : c_(connection), actor_(std::move(actor)) {}

    // As db::ExerciseRepository's, plus PermissionDenied.
    std::int64_t add(const db::ExerciseRecord& r,
                     const std::array<JointLimits, kJoints>& device_limits);
    void remove(const std::string& name);

  private:
    db::Connection& c_;
    accounts::Actor actor_;
};

}  // namespace exo::records
