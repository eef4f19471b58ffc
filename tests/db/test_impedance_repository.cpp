#include <gtest/gtest.h>

#include <limits>

#include <fmt/format.h>

#include "db/db_error.h"
#include "db/impedance_repository.h"
#include "db/session_repository.h"
#include "db_test_support.h"
#include "engine_fixture.h"

namespace exo::db {
namespace {

struct ImpedanceDb {
    explicit ImpedanceDb(const std::string& location) : db(location) {}
    Database db;
    std::int64_t subject =
        SubjectRepository(db.connection()).add(test::subjectS2(), test::deviceLimits());

    std::int64_t session(SessionKind kind, const std::string& started_at) {
        SessionStart start;
        start.subject_id = subject;
        start.exercise_name = kind == SessionKind::Assessment ? "assessment" : "paper";
        start.controller_kind = "nn-itsm";
        start.backend = "sim";
        start.kind = kind;
        SessionRepository sessions(db.connection());
        const std::int64_t id = sessions.begin(start);
        sessions.finish(id, SessionEnd{});
        db.connection().exec(
            fmt::format("UPDATE session SET started_at = '{}' WHERE id = {}", started_at, id));
        return id;
    }
};

class ImpedanceRepositories : public test::OnEachEngine {};
class SessionKinds : public test::OnEachEngine {};
EXO_ON_EACH_ENGINE(ImpedanceRepositories);
EXO_ON_EACH_ENGINE(SessionKinds);

StoredJointImpedance fittedJoint(double k) {
    StoredJointImpedance j;
    j.fitted = true;
    j.stiffness = {k, k - 0.1, k + 0.1};
    j.damping = {0.4, 0.35, 0.45};
    j.rest_angle = {0.2, 0.19, 0.21};
    j.reflex_gain = {2.0, 1.8, 2.2};
    j.reflex_threshold = {0.8, 0.75, 0.85};
    j.r2 = 0.97;
    j.catch_angle = 1.1;
    j.samples = 42000;
    return j;
}

TEST_P(ImpedanceRepositories, AFitReadsBackFigureForFigure) {
    ImpedanceDb t(location());
    const std::int64_t id = t.session(SessionKind::Assessment, "2026-12-01T09:00:00.000Z");
    StoredImpedance imp;
    imp.session_id = id;
    imp.from_assessment = true;
    imp.estimator_version = 3;
    imp.joints[0] = fittedJoint(3.0);
    imp.joints[1].fitted = false;
    imp.joints[1].reason = {NotFittedCode::TooSlow, 1, 0.031, 0.05};
    imp.joints[1].why_not = "too slow: the elbow never moved faster than 0.031 rad/s";
    imp.joints[1].samples = 120;
    imp.joints[1].single_speed_band = true;
    ImpedanceRepository repo(t.db.connection());
    repo.save(imp);

    const auto back = repo.find(id);
    ASSERT_TRUE(back.has_value());
    EXPECT_TRUE(back->from_assessment);
    EXPECT_EQ(back->estimator_version, 3);
    EXPECT_FALSE(back->computed_at.empty());
    const StoredJointImpedance& s = back->joints[0];
    EXPECT_TRUE(s.fitted);
    EXPECT_EQ(s.stiffness.value, 3.0);
    EXPECT_EQ(s.stiffness.ci_low, 2.9);
    EXPECT_EQ(s.stiffness.ci_high, 3.1);
    EXPECT_EQ(s.damping.ci_high, 0.45);
    EXPECT_EQ(s.rest_angle.value, 0.2);
    EXPECT_EQ(s.reflex_gain.ci_low, 1.8);
    EXPECT_EQ(s.reflex_threshold.value, 0.8);
    EXPECT_EQ(s.r2, 0.97);
    EXPECT_EQ(s.catch_angle, std::optional<double>(1.1));
    EXPECT_EQ(s.samples, 42000);
    EXPECT_FALSE(s.single_speed_band);
    const StoredJointImpedance& e = back->joints[1];
    EXPECT_FALSE(e.fitted);
    EXPECT_EQ(e.why_not, imp.joints[1].why_not);
    EXPECT_EQ(e.reason.code, NotFittedCode::TooSlow);
    EXPECT_EQ(e.reason.joint, 1);
    EXPECT_EQ(e.reason.measured, 0.031);
    EXPECT_EQ(e.reason.needed, 0.05);
    EXPECT_EQ(s.reason.code, NotFittedCode::None);
    EXPECT_EQ(e.samples, 120);
    EXPECT_TRUE(e.single_speed_band);
    EXPECT_FALSE(e.catch_angle.has_value());
    EXPECT_FALSE(repo.find(id + 1).has_value());
}

TEST_P(ImpedanceRepositories, AFitOfTheSameSessionReplacesTheEarlierOne) {
    ImpedanceDb t(location());
    const std::int64_t id = t.session(SessionKind::Exercise, "2026-12-01T09:00:00.000Z");
    StoredImpedance imp;
    imp.session_id = id;
    imp.joints = {fittedJoint(3.0), fittedJoint(6.0)};
    ImpedanceRepository repo(t.db.connection());
    repo.save(imp);
    imp.joints[0] = fittedJoint(4.0);
    imp.estimator_version = 2;
    repo.save(imp);
    EXPECT_EQ(t.db.connection().queryInt("SELECT count(*) FROM session_impedance_joint"), 2);
    EXPECT_EQ(repo.find(id)->joints[0].stiffness.value, 4.0);
    EXPECT_EQ(repo.find(id)->estimator_version, 2);
}

TEST_P(ImpedanceRepositories, ASubjectsFitsListInTheOrderOfTheirSessions) {
    ImpedanceDb t(location());
    // Started out of id order: the list follows the sessions' start.
    const std::int64_t later = t.session(SessionKind::Exercise, "2026-12-08T10:00:00.000Z");
    const std::int64_t first = t.session(SessionKind::Assessment, "2026-12-01T09:00:00.000Z");
    const std::int64_t unfitted = t.session(SessionKind::Exercise, "2026-12-02T09:00:00.000Z");
    ImpedanceRepository repo(t.db.connection());
    for (const auto& [id, k] : {std::pair{later, 5.0}, std::pair{first, 3.0}}) {
        StoredImpedance imp;
        imp.session_id = id;
        imp.from_assessment = id == first;
        imp.joints = {fittedJoint(k), fittedJoint(k)};
        repo.save(imp);
    }
    const auto other =
        SubjectRepository(t.db.connection()).add(test::subjectS2("S2-0002"), test::deviceLimits());
    const auto list = repo.listForSubject(t.subject);
    ASSERT_EQ(list.size(), 2u);  // the session without a fit is not listed
    EXPECT_EQ(list[0].session_id, first);
    EXPECT_EQ(list[0].kind, SessionKind::Assessment);
    EXPECT_EQ(list[0].started_at, "2026-12-01T09:00:00.000Z");
    EXPECT_EQ(list[0].impedance.joints[1].stiffness.value, 3.0);
    EXPECT_EQ(list[1].session_id, later);
    EXPECT_EQ(list[1].kind, SessionKind::Exercise);
    EXPECT_EQ(list[1].status, SessionStatus::Completed);
    EXPECT_NE(list[1].session_id, unfitted);
    EXPECT_TRUE(repo.listForSubject(other).empty());
}

TEST_P(ImpedanceRepositories, RefusesAnUnknownSessionANonFiniteFigureAndAMissingReason) {
    ImpedanceDb t(location());
    const std::int64_t id = t.session(SessionKind::Exercise, "2026-12-01T09:00:00.000Z");
    ImpedanceRepository repo(t.db.connection());
    StoredImpedance imp;
    imp.session_id = id + 7;
    imp.joints = {fittedJoint(3.0), fittedJoint(6.0)};
    try {
        repo.save(imp);
        FAIL() << "an unknown session was accepted";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("no session with id"), std::string::npos);
    }
    imp.session_id = id;
    imp.joints[1].damping.ci_high = std::numeric_limits<double>::quiet_NaN();
    try {
        repo.save(imp);
        FAIL() << "a NaN interval was accepted";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("elbow joint's fit has a non-finite figure"),
                  std::string::npos)
            << e.what();
    }
    imp.joints[1] = StoredJointImpedance{};  // not fitted, and no reason given
    try {
        repo.save(imp);
        FAIL() << "a joint not fitted without a reason was accepted";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("why_not must say why"), std::string::npos);
    }
    imp.joints[1].why_not = "too short";  // words without a code
    EXPECT_THROW(repo.save(imp), ValidationError);
    imp.joints[1].reason.code = static_cast<NotFittedCode>(kLastNotFittedCode + 1);
    try {
        repo.save(imp);
        FAIL() << "an unknown reason code was accepted";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("reason code 9 is unknown (0 to 8)"),
                  std::string::npos)
            << e.what();
    }
    imp.joints[1] = fittedJoint(6.0);  // fitted, with a reason why not
    imp.joints[1].reason.code = NotFittedCode::TooShort;
    try {
        repo.save(imp);
        FAIL() << "a fitted joint with a reason was accepted";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("marked fitted with a reason"), std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(repo.find(id).has_value());  // nothing was written
}

TEST_P(SessionKinds, IsStoredAndReadBackWithTheSession) {
    ImpedanceDb t(location());
    const std::int64_t a = t.session(SessionKind::Assessment, "2026-12-01T09:00:00.000Z");
    const std::int64_t e = t.session(SessionKind::Exercise, "2026-12-01T10:00:00.000Z");
    SessionRepository sessions(t.db.connection());
    EXPECT_EQ(sessions.get(a).kind, SessionKind::Assessment);
    EXPECT_EQ(sessions.get(e).kind, SessionKind::Exercise);
    EXPECT_EQ(parseSessionKind("assessment"), SessionKind::Assessment);
    EXPECT_THROW(parseSessionKind("stretch"), DbError);
    EXPECT_THROW(t.db.connection().exec("UPDATE session SET kind = 'stretch'"), DbError);
}

}  // namespace
}  // namespace exo::db
