#include "services/session/stored_run.h"

#include <stdexcept>

#include <fmt/format.h>

namespace exo::services {

std::array<JointLimits, kJoints> subjectRangeOfMotion(const db::Subject& s,
                                                      std::array<JointLimits, kJoints> l) {
    for (int j = 0; j < kJoints; ++j) {
        if (!s.rom[j]) continue;
        l[j].position_min = s.rom[j]->min;
        l[j].position_max = s.rom[j]->max;
    }
    return l;
}

StoredRun resolveStoredRun(db::Database& database, const std::string& subject_code,
                           const std::string& exercise_name, const RunRequest& base) {
    StoredRun stored;
    stored.subject = db::SubjectRepository(database.connection()).getByCode(subject_code);
    stored.exercise = db::ExerciseRepository(database.connection()).getByName(exercise_name);

    ResolvedRun& run = stored.run;
    applyConfigChoices(base, run);
    run.subject = SubjectSpec{stored.subject.code, stored.subject.body()};
    run.plant.kind = PlantKind::Exo;  // sessions drive the exoskeleton worn by the subject
    run.plant.params = run.config.plant;
    run.plant.subject = run.subject;
    run.exercise = db::runnableExercise(stored.exercise);
    run.range_of_motion = subjectRangeOfMotion(stored.subject, run.config.plant.limits);
    try {
        validateExercise(run.exercise, run.range_of_motion);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(
            fmt::format("exercise '{}' does not fit subject {}'s allowed range of motion: {}",
                        exercise_name, stored.subject.code, e.what()));
    }
    run.duration = base.duration ? *base.duration : run.exercise.duration;
    return stored;
}

WeightsOffer offerWeights(db::Database& database, const db::Subject& subject,
                          const Controller& controller) {
    db::WeightsLookup lookup =
        db::WeightsRepository(database.connection()).latestMatching(subject.id, controller);
    WeightsOffer offer;
    offer.refused = std::move(lookup.refused);
    offer.unfinished = std::move(lookup.unfinished);
    for (db::WeightsRecord& w : offer.unfinished) w.blob.clear();
    if (lookup.match) {
        offer.match = std::move(lookup.match);
        offer.match->blob.clear();
    }
    return offer;
}

}  // namespace exo::services
