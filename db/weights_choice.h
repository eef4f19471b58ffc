#pragma once
// Which learned weights a session starts from: none, the subject's latest set from a
// completed or stopped session (the default offer: WeightsRecord::fromFinishedSession), or
// the set of one named session, chosen on
// purpose, which may be one that did not finish.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/control/controller.h"
#include "db/connection.h"
#include "db/subject_repository.h"
#include "db/weights_repository.h"

namespace exo::db {

struct WeightsChoice {
    enum class Kind { Scratch, LatestCompleted, FromSession };
    Kind kind = Kind::Scratch;
    std::int64_t session_id = 0;  // FromSession

    static WeightsChoice scratch() { return {}; }
    static WeightsChoice latestCompleted() { return {Kind::LatestCompleted, 0}; }
    static WeightsChoice fromSession(std::int64_t id) { return {Kind::FromSession, id}; }
    // --reuse-weights and the GUI's check box: on, the latest completed set.
    static WeightsChoice reuse(bool on) { return on ? latestCompleted() : scratch(); }
};

struct WeightsPick {
    std::optional<WeightsRecord> record;    // none: start from scratch
    std::vector<std::string> refused;       // newer sets that do not fit, and why
    std::vector<WeightsRecord> unfinished;  // newer fitting sets of unfinished sessions
};

// The set `choice` names for `subject` and `controller`, its blob not yet loaded. Throws
// ValidationError when a named session does not exist, is another subject's, stored no
// weights, or its weights do not fit the controller.
WeightsPick pickWeights(Connection& connection, const Subject& subject,
                        const Controller& controller, const WeightsChoice& choice);

}  // namespace exo::db
