#pragma once
// The passive stretch assessment of a stored subject (`session assess`, the Session page's
// "Passive stretch assessment"): the protocol resolved for the subject's body and allowed
// range of motion, as a StoredRun whose exercise is the protocol's stand-in (not a stored
// exercise), recorded with the kind "assessment".
#include <string>

#include "db/database.h"
#include "services/session/stored_run.h"

namespace exo::services {

// `base` gives the config, seed, noise and the assessment's options (its defaults when unset);
// a controller other than the assessment's is refused (resolveRun says why). Throws
// db::NotFound for an unknown subject, std::invalid_argument when the range leaves nothing to
// stretch through.
StoredRun resolveStoredAssessment(db::Database& database, const std::string& subject_code,
                                  const RunRequest& base);

}  // namespace exo::services
