// The joint impedance of recorded sessions (services/impedance, issue 21): stored at a
// session's end, the session's kind, an assessment of a stored subject fitted again from its
// row as its end did.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/config/controller_factory.h"
#include "db/impedance_repository.h"
#include "service_test_support.h"
#include "services/impedance/impedance_record.h"
#include "services/impedance/session_impedance.h"
#include "services/impedance/stored_assessment.h"

namespace exo {
namespace {

struct TempDatabase {
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() /
        ("exorehab-impedance-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    db::Database database{(dir / "db.sqlite").string()};
    static inline int counter = 0;
    ~TempDatabase() {
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
    }
};

services::RecordedReport runStored(db::Database& database, const services::StoredRun& stored,
                                   std::vector<std::string> injections = {}) {
    auto controller = makeController(stored.run.config, stored.run.plant);
    services::SessionOptions options;
    options.command = "test";
    options.injections = std::move(injections);
    services::SessionControl control;
    return services::runRecordedSessionAndEstimate(
        database, stored, db::WeightsChoice::reuse(false), *controller, options, control);
}

TEST(SessionImpedance, ACompletedSessionIsFittedAndStoredAtItsEnd) {
    TempDatabase t;
    const auto stored = test::storeSubjectAndResolve(t.database, 12.0);
    const auto r = runStored(t.database, stored);
    ASSERT_EQ(r.recorded.status, db::SessionStatus::Completed);
    ASSERT_TRUE(r.impedance.has_value()) << services::notEstimatedText(r.impedance_not_estimated);
    EXPECT_FALSE(r.impedance->from_assessment);
    EXPECT_EQ(r.impedance->estimator_version, services::kImpedanceEstimatorVersion);
    const auto back = db::ImpedanceRepository(t.database.connection()).find(r.recorded.session_id);
    ASSERT_TRUE(back.has_value());
    for (int j = 0; j < kJoints; ++j) {
        const auto& joint = back->joints[static_cast<std::size_t>(j)];
        EXPECT_EQ(joint.fitted, r.impedance->joints[static_cast<std::size_t>(j)].fitted);
        EXPECT_EQ(joint.reason.code, r.impedance->joints[static_cast<std::size_t>(j)].reason.code);
        if (!joint.fitted) {
            EXPECT_FALSE(joint.why_not.empty());
            EXPECT_NE(joint.reason.code, db::NotFittedCode::None);
        }
    }
    EXPECT_EQ(db::SessionRepository(t.database.connection()).get(r.recorded.session_id).kind,
              db::SessionKind::Exercise);
}

// verifies: RC-42
TEST(SessionImpedance, AnOrdinarySessionThatDidNotCompleteIsNotFitted) {
    TempDatabase t;
    const auto stored = test::storeSubjectAndResolve(t.database, 12.0);
    const auto r = runStored(t.database, stored, {"estop@2"});
    ASSERT_EQ(r.recorded.status, db::SessionStatus::Aborted);
    EXPECT_FALSE(r.impedance.has_value());
    EXPECT_EQ(r.impedance_not_estimated.code, services::NotEstimatedCode::NotCompleted);
    EXPECT_EQ(services::notEstimatedText(r.impedance_not_estimated),
              "only completed sessions are fitted");
    EXPECT_FALSE(
        db::ImpedanceRepository(t.database.connection()).find(r.recorded.session_id).has_value());
}

TEST(SessionImpedance, AnAssessmentIsStoredWithItsKindAndFitsAgainTheSame) {
    TempDatabase t;
    test::storeSubjectAndResolve(t.database, 1.0);  // stores P-0001
    const auto stored = services::resolveStoredAssessment(t.database, "P-0001", {});
    EXPECT_TRUE(stored.run.isAssessment());
    EXPECT_EQ(stored.exercise.id, 0);  // the protocol, not a stored exercise
    const auto r = runStored(t.database, stored);
    ASSERT_EQ(r.recorded.status, db::SessionStatus::Completed) << r.recorded.end_reason;
    const auto id = r.recorded.session_id;
    EXPECT_EQ(db::SessionRepository(t.database.connection()).get(id).kind,
              db::SessionKind::Assessment);
    ASSERT_TRUE(r.impedance.has_value()) << services::notEstimatedText(r.impedance_not_estimated);
    EXPECT_TRUE(r.impedance->from_assessment);
    EXPECT_TRUE(r.impedance->joints[0].fitted) << r.impedance->joints[0].why_not;
    EXPECT_TRUE(r.impedance->joints[1].fitted) << r.impedance->joints[1].why_not;

    // Rebuilt from the session's row alone (its snapshot), the fit is the same.
    const auto again =
        services::storedImpedance(id, services::estimateStoredSession(t.database, id));
    EXPECT_TRUE(again.from_assessment);
    for (int j = 0; j < kJoints; ++j) {
        const auto& a = r.impedance->joints[static_cast<std::size_t>(j)];
        const auto& b = again.joints[static_cast<std::size_t>(j)];
        EXPECT_EQ(a.stiffness.value, b.stiffness.value) << j;
        EXPECT_EQ(a.damping.ci_high, b.damping.ci_high) << j;
        EXPECT_EQ(a.reflex_threshold.value, b.reflex_threshold.value) << j;
        EXPECT_EQ(a.samples, b.samples) << j;
    }
}

TEST(SessionImpedance, AnUnknownSubjectOrSessionIsAClearError) {
    TempDatabase t;
    EXPECT_THROW(services::resolveStoredAssessment(t.database, "P-9999", {}), std::exception);
    try {
        services::estimateStoredSession(t.database, 42);
        FAIL() << "an unknown session was estimated";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("no session with id 42"), std::string::npos);
    }
}

}  // namespace
}  // namespace exo
