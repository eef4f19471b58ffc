#pragma once
// A subject's stored joint impedance for the GUI's tests and screenshots: three passive
// stretch assessments on one day (their spread gives the MDC), an ordinary session later that
// day, a fourth assessment a week later whose stiffness has risen beyond the band, and an
// ordinary session after it too short to fit the elbow.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "db/database.h"
#include "db/impedance_repository.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"

namespace exo::ui::test {

struct SeededFit {
    const char* started_at;
    bool assessment;
    double shoulder_k;
    double elbow_k;
    bool elbow_fitted = true;
};

inline const std::vector<SeededFit>& seededFits() {
    static const std::vector<SeededFit> fits = {
        {"2026-12-01T09:00:00.000Z", true, 3.0, 6.0},
        {"2026-12-01T09:20:00.000Z", true, 3.2, 6.3},
        {"2026-12-01T09:40:00.000Z", true, 3.4, 5.7},
        {"2026-12-01T11:00:00.000Z", false, 3.1, 6.1},
        {"2026-12-08T09:00:00.000Z", true, 4.4, 7.6},
        {"2026-12-08T11:00:00.000Z", false, 4.3, 0.0, false},
    };
    return fits;
}

inline db::StoredJointImpedance seededJoint(double k, bool assessment) {
    const double w = assessment ? 1.0 : 3.0;  // an ordinary session's wider intervals
    db::StoredJointImpedance j;
    j.fitted = true;
    j.stiffness = {k, k - 0.15 * w, k + 0.15 * w};
    j.damping = {k / 8.0, k / 8.0 - 0.03 * w, k / 8.0 + 0.03 * w};
    j.rest_angle = {0.3, 0.28, 0.32};
    j.reflex_gain = {k / 2.0, k / 2.0 - 0.2 * w, k / 2.0 + 0.2 * w};
    j.reflex_threshold = {0.8, 0.7, 0.9};
    j.r2 = assessment ? 0.96 : 0.81;
    if (assessment) {
        j.catch_angle = 1.05;
        // The range at the end-feel torque, narrower as the joint stiffens.
        j.range = db::StoredRange{
            {-0.3, StretchEnd::Plan, 3.1}, {1.6 - 0.1 * k, StretchEnd::EndFeel, 10.0}, 10.0};
    }
    j.samples = assessment ? 96000 : 60000;
    j.single_speed_band = !assessment;
    return j;
}

// The elbow of the last ordinary session: 4.2 s of motion, 10 s needed.
inline db::StoredJointImpedance tooShortElbow() {
    db::StoredJointImpedance j;
    j.reason = {db::NotFittedCode::TooShort, 1, 4.2, 10.0};
    j.why_not = "too short: the elbow moved for 4.2 s (a fit needs at least 10 s of motion)";
    j.single_speed_band = true;
    return j;
}

// Stores the sessions and fits above for the subject `code` (stored already).
inline void seedImpedanceHistory(db::Database& database, const std::string& code) {
    db::Connection& c = database.connection();
    const auto subject = db::SubjectRepository(c).getByCode(code);
    db::SessionRepository sessions(c);
    db::ImpedanceRepository fits(c);
    for (const SeededFit& f : seededFits()) {
        db::SessionStart start;
        start.subject_id = subject.id;
        start.exercise_name = f.assessment ? "passive stretch assessment" : "paper";
        start.controller_kind = f.assessment ? "model-pd" : "nn-itsm";
        start.backend = "sim";
        start.kind = f.assessment ? db::SessionKind::Assessment : db::SessionKind::Exercise;
        const std::int64_t id = sessions.begin(start);
        sessions.finish(id, db::SessionEnd{});
        c.exec(fmt::format("UPDATE session SET started_at = '{}' WHERE id = {}", f.started_at, id));
        db::StoredImpedance imp;
        imp.session_id = id;
        imp.from_assessment = f.assessment;
        imp.joints = {seededJoint(f.shoulder_k, f.assessment),
                      f.elbow_fitted ? seededJoint(f.elbow_k, f.assessment) : tooShortElbow()};
        fits.save(imp);
    }
}

}  // namespace exo::ui::test
