#include "ui/app/common/database_reads.h"

#include <algorithm>

namespace exo::ui {

std::vector<db::Subject> DatabaseReads::subjects(bool include_archived) const {
    return db::SubjectRepository(connection_).list(include_archived);
}

SubjectHistory DatabaseReads::history(std::int64_t subject_id) const {
    SubjectHistory h;
    h.sessions = db::SessionRepository(connection_).listForSubject(subject_id);
    h.weights = db::WeightsRepository(connection_).list(subject_id);
    std::sort(h.weights.begin(), h.weights.end(),
              [](const auto& a, const auto& b) { return a.id > b.id; });
    return h;
}

std::vector<db::SessionRecord> DatabaseReads::sessions() const {
    return db::SessionRepository(connection_).list();
}

std::vector<db::ExerciseRecord> DatabaseReads::exercises() const {
    return db::ExerciseRepository(connection_).list();
}

}  // namespace exo::ui
