#include "services/impedance/stored_assessment.h"

#include <fmt/format.h>

#include "db/subject_repository.h"

namespace exo::services {

StoredRun resolveStoredAssessment(db::Database& database, const std::string& subject_code,
                                  const RunRequest& base) {
    StoredRun stored;
    stored.subject = db::SubjectRepository(database.connection()).getByCode(subject_code);
    RunRequest request = base;
    request.subject = fmt::format("{}:{}", stored.subject.body_mass_kg, stored.subject.height_m);
    for (int j = 0; j < kJoints; ++j) {
        if (const auto& rom = stored.subject.rom[static_cast<std::size_t>(j)])
            request.range_of_motion[static_cast<std::size_t>(j)] = JointRange{rom->min, rom->max};
    }
    if (!request.assessment) request.assessment = AssessmentOptions{};
    try {
        stored.run = resolveRun(request);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("no passive stretch assessment for subject {}: {}",
                                                subject_code, e.what()));
    }
    stored.run.subject = SubjectSpec{stored.subject.code, stored.subject.body()};
    stored.run.plant.subject = stored.run.subject;
    stored.exercise.exercise = stored.run.exercise;  // the protocol's stand-in, id 0: not stored
    return stored;
}

}  // namespace exo::services
