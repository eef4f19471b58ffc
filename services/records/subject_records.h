#pragma once
// Subjects, as an actor changes them: the permission checked (archiving needs an
// administrator), the change made and its audit row (with old and new values) written in
// one transaction. Reads need no record: use db::SubjectRepository.
#include <array>
#include <cstdint>
#include <string>

#include "core/model/plant_params.h"
#include "db/connection.h"
#include "db/subject_repository.h"
#include "services/accounts/actor.h"

namespace exo::records {

class SubjectRecords {
  public:
    SubjectRecords(db::Connection& connection, accounts::Actor actor)
        : c_(connection), actor_(std::move(actor)) {}

    // As db::SubjectRepository's, plus PermissionDenied.
    std::int64_t add(const db::Subject& s, const std::array<JointLimits, kJoints>& device_limits);
    void update(const db::Subject& s, const std::array<JointLimits, kJoints>& device_limits);
    void setArchived(const std::string& code, bool archived);
    // Undoing a registration (a subject without sessions).
    void remove(const std::string& code);

  private:
    db::Connection& c_;
    accounts::Actor actor_;
};

}  // namespace exo::records
