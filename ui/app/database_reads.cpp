#include "ui/app/database_reads.h"

#include <algorithm>

namespace exo::ui {

std::vector<db::Subject> DatabaseReads::subjects(bool include_archived) const {
    return db::SubjectRepository(database_.connection()).list(include_archived);
}

SubjectHistory DatabaseReads::history(std::int64_t subject_id) const {
    SubjectHistory h;
    for (auto& s : db::SessionRepository(database_.connection()).list()) {
        if (s.subject_id == subject_id) h.sessions.push_back(std::move(s));
    }
    std::sort(h.sessions.begin(), h.sessions.end(),
              [](const auto& a, const auto& b) { return a.id > b.id; });
    h.weights = db::WeightsRepository(database_.connection()).list(subject_id);
    std::sort(h.weights.begin(), h.weights.end(),
              [](const auto& a, const auto& b) { return a.id > b.id; });
    return h;
}

std::vector<db::ExerciseRecord> DatabaseReads::exercises() const {
    return db::ExerciseRepository(database_.connection()).list();
}

}  // namespace exo::ui
