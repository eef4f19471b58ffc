#pragma once
// Learned controller weights per subject and controller kind, versioned 1, 2, 3...,
// each with the session that produced it. A set is offered to a controller only when
// its blob header (kind, joints, shape, value count) matches what that controller saves.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/control/controller.h"
#include "db/connection.h"

namespace exo::db {

struct WeightsRecord {
    std::int64_t id = 0;
    std::int64_t subject_id = 0;
    std::string controller_kind;
    int version = 0;
    std::optional<std::int64_t> session_id;
    std::vector<std::uint8_t> blob;
    std::string created_at;
};

struct WeightsLookup {
    std::optional<WeightsRecord> match;  // the newest set that fits, if any
    std::vector<std::string> refused;    // why each newer set was passed over
};

class WeightsRepository {
  public:
    explicit WeightsRepository(Connection& connection) : c_(connection) {}

    // Stores the blob as the next version for (subject, kind); returns the record.
    // Throws DbError when the blob is not a valid learned-state blob of that kind.
    WeightsRecord save(std::int64_t subject_id, std::string_view controller_kind,
                       const std::vector<std::uint8_t>& blob,
                       std::optional<std::int64_t> session_id);
    std::vector<WeightsRecord> list(std::int64_t subject_id) const;
    // The newest set of this subject whose header fits `controller`; newer sets that do
    // not fit are listed with the reason (never loaded blindly).
    WeightsLookup latestMatching(std::int64_t subject_id, const Controller& controller) const;

  private:
    Connection& c_;
};

// Empty when `blob` fits `controller`, else the reason it does not (kind, joints, shape).
std::string weightsMismatch(const std::vector<std::uint8_t>& blob, const Controller& controller);

}  // namespace exo::db
