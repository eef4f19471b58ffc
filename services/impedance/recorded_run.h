#pragma once
// What a recorded session ran with, rebuilt from its row (the config snapshot: the config
// file's text, the subject's body, the range of motion, an assessment's options) so that its
// log can be fitted again (`session estimate`, the session report) as the session's end did.
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "services/session/run_request.h"

namespace exo::services {

// Throws std::invalid_argument naming the session when its snapshot cannot be read.
ResolvedRun recordedRun(const db::SessionRecord& session, const db::Subject& subject);

}  // namespace exo::services
