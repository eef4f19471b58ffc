#pragma once
// How a session ended, decided once from what the loop reported and who asked for its stop:
// the status (stopped only for the therapist's Stop before the planned end; a stop the
// application made itself ends ended_early), the English reason, the same as data, and the
// exercise time delivered against the time planned (on the exercise's own clock tau).
#include <optional>
#include <string>

#include "core/runtime/session_loop.h"
#include "db/session_repository.h"
#include "db/stop_cause.h"

namespace exo::services {

struct SessionEnding {
    db::SessionStatus status = db::SessionStatus::Completed;
    std::string reason;  // English (the CLI; the GUI words `cause`)
    db::EndCause cause;
    db::ExerciseTime exercise;
};

// `stop`: who asked for the smooth stop that took effect (SessionControl::effectiveStop);
// `end_tau`: tau where the exercise ended (SessionConsumers::exerciseEndTau); `planned`: the
// exercise's planned length, s.
SessionEnding sessionEnding(const SessionResult& loop, std::optional<db::StopCause> stop,
                            std::optional<double> end_tau, double planned);

}  // namespace exo::services
