#pragma once
// Learned controller weights per subject and controller kind, versioned 1, 2, 3...,
// each with the session that produced it. A set is offered to a controller only when
// its blob header (kind, joints, shape, value count) matches what that controller saves,
// and by default only when its session completed: an aborted or rescued session's set is
// kept but has to be chosen on purpose (it may have adapted to a fault).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/control/controller.h"
#include "db/connection.h"
#include "db/session_repository.h"

namespace exo::db {

struct WeightsRecord {
    std::int64_t id = 0;
    std::int64_t subject_id = 0;
    std::string controller_kind;
    int version = 0;
    std::optional<std::int64_t> session_id;
    std::vector<std::uint8_t> blob;
    std::string created_at;
    // How the session that produced it ended; none when it came from no session.
    std::optional<SessionStatus> session_status;

    // From a session whose loop ran as it should (completed, or stopped by the therapist):
    // offered by default. Any other end (ended early, aborted, interrupted) only when chosen.
    bool fromFinishedSession() const { return session_status && ranToItsEnd(*session_status); }
};

struct WeightsLookup {
    std::optional<WeightsRecord> match;  // the newest fitting set of a completed or stopped session
    std::vector<std::string> refused;    // why each newer set that does not fit was refused
    // Newer sets that fit but whose session did not complete (newest first): kept, and
    // only used when chosen on purpose.
    std::vector<WeightsRecord> unfinished;
};

class WeightsRepository {
  public:
    explicit WeightsRepository(Connection& connection) : c_(connection) {}

    // Stores the blob as the next version for (subject, kind); returns the record.
    // Throws DbError when the blob is not a valid learned-state blob of that kind, or
    // when a value in it is not finite.
    WeightsRecord save(std::int64_t subject_id, std::string_view controller_kind,
                       const std::vector<std::uint8_t>& blob,
                       std::optional<std::int64_t> session_id);
    std::vector<WeightsRecord> list(std::int64_t subject_id) const;
    // The newest set of this subject from a completed session whose header fits
    // `controller`; newer sets that do not fit are listed with the reason (never loaded
    // blindly), newer fitting ones from unfinished sessions apart.
    WeightsLookup latestMatching(std::int64_t subject_id, const Controller& controller) const;
    // The newest set learned in session `session_id`, whatever its end; none when it
    // stored none (an interrupted session, or values that were not finite).
    std::optional<WeightsRecord> learnedIn(std::int64_t session_id) const;

  private:
    Connection& c_;
};

// Empty when `blob` fits `controller`, else the reason it does not (kind, joints, shape).
std::string weightsMismatch(const std::vector<std::uint8_t>& blob, const Controller& controller);
// Empty when every value in `blob` is finite, else which one is not (e.g. "value 17 of
// 120 is nan"); the reason when it is no valid blob.
std::string nonFiniteWeights(const std::vector<std::uint8_t>& blob);

}  // namespace exo::db
