#pragma once
// A session of a stored subject on a stored exercise: the run resolved from the
// database, the subject's range of motion narrowing the device's, and the learned
// weights the session may start from.
#include <optional>
#include <string>
#include <vector>

#include "core/control/controller.h"
#include "db/database.h"
#include "db/exercise_repository.h"
#include "db/subject_repository.h"
#include "db/weights_repository.h"
#include "services/session/run_request.h"

namespace exo::services {

struct StoredRun {
    ResolvedRun run;
    db::Subject subject;
    db::ExerciseRecord exercise;
};

// `base` gives the config, controller, duration, seed and noise; subject and exercise
// come from the file. Throws db::NotFound, or std::invalid_argument naming the joint and
// the limit when the exercise leaves the subject's allowed range of motion.
StoredRun resolveStoredRun(db::Database& database, const std::string& subject_code,
                           const std::string& exercise_name, const RunRequest& base);

// The device's limits narrowed to the range the therapist allows for this subject.
std::array<JointLimits, kJoints> subjectRangeOfMotion(const db::Subject& subject,
                                                      std::array<JointLimits, kJoints> device);

// The learned weights a session of `subject` with `controller` would start from (the
// newest set from a completed session that fits), why newer sets do not fit, and the
// newer fitting sets of sessions that did not complete (only chosen on purpose). No blob
// is loaded.
struct WeightsOffer {
    std::optional<db::WeightsRecord> match;
    std::vector<std::string> refused;
    std::vector<db::WeightsRecord> unfinished;
};
WeightsOffer offerWeights(db::Database& database, const db::Subject& subject,
                          const Controller& controller);

}  // namespace exo::services
