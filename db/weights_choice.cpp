#include "db/weights_choice.h"

#include <fmt/format.h>

#include "db/db_error.h"
#include "db/session_repository.h"

namespace exo::db {
namespace {

WeightsRecord fromSession(Connection& c, const Subject& subject, const Controller& controller,
                          std::int64_t session_id) {
    const auto session = SessionRepository(c).find(session_id);
    if (!session) {
        throw ValidationError(fmt::format(
            "no session with id {}: name a session of subject {} whose weights to start from",
            session_id, subject.code));
    }
    if (session->subject_id != subject.id) {
        throw ValidationError(fmt::format(
            "session {} is of subject {}, not {}: start from weights of {}'s own sessions",
            session_id, session->subject_code, subject.code, subject.code));
    }
    auto record = WeightsRepository(c).learnedIn(session_id);
    if (!record) {
        throw ValidationError(fmt::format(
            "session {} ({}) stored no learned weights: name another session of subject {}",
            session_id, toString(session->status), subject.code));
    }
    if (const std::string why = weightsMismatch(record->blob, controller); !why.empty()) {
        throw ValidationError(fmt::format(
            "the learned weights of session {} (version {}) do not fit controller '{}': {}",
            session_id, record->version, controller.kind(), why));
    }
    return std::move(*record);
}

}  // namespace

WeightsPick pickWeights(Connection& c, const Subject& subject, const Controller& controller,
                        const WeightsChoice& choice) {
    WeightsPick pick;
    switch (choice.kind) {
        case WeightsChoice::Kind::Scratch:
            break;
        case WeightsChoice::Kind::LatestCompleted: {
            WeightsLookup lookup = WeightsRepository(c).latestMatching(subject.id, controller);
            pick.record = std::move(lookup.match);
            pick.refused = std::move(lookup.refused);
            pick.unfinished = std::move(lookup.unfinished);
            break;
        }
        case WeightsChoice::Kind::FromSession:
            pick.record = fromSession(c, subject, controller, choice.session_id);
            break;
    }
    return pick;
}

}  // namespace exo::db
