#include <gtest/gtest.h>

#include <thread>

#include "core/control/learned_state_blob.h"
#include "core/control/nn_itsm_controller.h"
#include "db/db_error.h"
#include "db/exercise_repository.h"
#include "db/exercise_snapshot.h"
#include "db/session_recording.h"
#include "db/telemetry_log.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

using test::TempDir;

struct Fixture {
    TempDir dir;
    Database db{dir.file("db.sqlite")};
    Subject subject = [this] {
        SubjectRepository(db.connection()).add(test::subjectS2(), test::deviceLimits());
        return SubjectRepository(db.connection()).getByCode("S2-0001");
    }();
    TelemetryRing telemetry{8192};
    EventRing events{64};

    SessionRequest request(bool reuse = false) {
        SessionRequest r;
        r.subject = subject;
        r.exercise = ExerciseRepository(db.connection()).getByName("paper");
        r.config_snapshot = "controller:\n  kind: nn-itsm\n";
        r.backend = "sim";
        r.reuse_weights = reuse;
        return r;
    }
};

// A stand-in runtime: `n` samples, then the given end.
SessionBody bodyPushing(std::uint64_t n, SessionStatus status, std::string reason) {
    return [=](Controller&, TelemetryRing& t, EventRing&, const SessionRecorder&) {
        for (std::uint64_t k = 0; k < n; ++k) {
            while (t.readAvailable() > 4000) std::this_thread::yield();
            t.push(test::sampleAt(k));
        }
        SessionOutcome out;
        out.status = status;
        out.end_reason = reason;
        out.timing_json = R"({"overruns": 0})";
        out.metrics_json = R"({"peak_s_norm": 0.25})";
        return out;
    };
}

TEST(RecordSession, RoundTripStoresRowLogAndLearnedWeights) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    const RecordedSession r = recordSession(f.db, f.request(), controller, f.telemetry, f.events,
                                            bodyPushing(3210, SessionStatus::Completed, "done"));
    EXPECT_EQ(r.status, SessionStatus::Completed);
    EXPECT_FALSE(r.initial_weights.has_value());
    ASSERT_TRUE(r.saved_weights.has_value());
    EXPECT_EQ(r.saved_weights->version, 1);
    EXPECT_EQ(r.saved_weights->session_id, std::optional<std::int64_t>(r.session_id));

    const SessionRecord row = SessionRepository(f.db.connection()).get(r.session_id);
    EXPECT_EQ(row.status, SessionStatus::Completed);
    EXPECT_EQ(row.end_reason, std::optional<std::string>("done"));
    EXPECT_EQ(row.subject_code, "S2-0001");
    EXPECT_EQ(row.controller_kind, "nn-itsm");
    EXPECT_EQ(row.metrics_json, std::optional<std::string>(R"({"peak_s_norm": 0.25})"));
    ASSERT_TRUE(row.timing_json.has_value());
    EXPECT_NE(row.timing_json->find("\"samples_written\":3210"), std::string::npos)
        << *row.timing_json;
    EXPECT_EQ(exerciseFromSnapshotYaml(row.exercise_snapshot).exercise.joints[1].phi,
              paperProtocol().joints[1].phi);

    const auto back = TelemetryLogReader(f.db.connection()).readAll(r.session_id);
    ASSERT_EQ(back.size(), 3210u);
    for (std::uint64_t k = 0; k < back.size(); ++k)
        test::expectSameSample(back[k], test::sampleAt(k));
}

// Metrics built on the recorder thread are taken once it has drained the rings.
TEST(RecordSession, MetricsAfterRecordingSeeEverySample) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    std::uint64_t seen = 0;
    SessionRequest request = f.request();
    request.recorder.on_sample = [&seen](const TelemetrySample&) { ++seen; };
    const auto push = bodyPushing(2345, SessionStatus::Completed, "done");
    const SessionBody body = [&](Controller& c, TelemetryRing& t, EventRing& e,
                                 const SessionRecorder& r) {
        SessionOutcome out = push(c, t, e, r);
        out.metrics_after_recording = [&seen] {
            return "{\"samples\": " + std::to_string(seen) + "}";
        };
        return out;
    };
    const auto r = recordSession(f.db, request, controller, f.telemetry, f.events, body);
    EXPECT_EQ(SessionRepository(f.db.connection()).get(r.session_id).metrics_json,
              std::optional<std::string>(R"({"samples": 2345})"));
}

TEST(RecordSession, AbortedSessionsKeepTheirReasonAndStoreNoWeights) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    const auto r = recordSession(f.db, f.request(), controller, f.telemetry, f.events,
                                 bodyPushing(10, SessionStatus::Aborted, "emergency stop"));
    EXPECT_EQ(r.status, SessionStatus::Aborted);
    EXPECT_FALSE(r.saved_weights.has_value());
    EXPECT_EQ(SessionRepository(f.db.connection()).get(r.session_id).end_reason,
              std::optional<std::string>("emergency stop"));
    const auto thrower = [](Controller&, TelemetryRing&, EventRing&,
                            const SessionRecorder&) -> SessionOutcome {
        throw std::runtime_error("drive 2 did not enable");
    };
    const auto failed =
        recordSession(f.db, f.request(), controller, f.telemetry, f.events, thrower);
    EXPECT_EQ(failed.status, SessionStatus::Aborted);
    EXPECT_EQ(failed.end_reason, "the runtime failed: drive 2 did not enable");
}

std::vector<std::uint8_t> stateWithValue(const Controller& c, double value) {
    LearnedState s = decodeLearnedState(c.saveLearnedState());
    for (auto& v : s.values) v = value;
    return encodeLearnedState(s);
}

TEST(Weights, LatestMatchingSetIsLoadedAndVersionsCount) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    WeightsRepository weights(f.db.connection());
    weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 0.125), std::nullopt);
    const auto second =
        weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 0.25), std::nullopt);
    EXPECT_EQ(second.version, 2);
    const auto lookup = weights.latestMatching(f.subject.id, controller);
    ASSERT_TRUE(lookup.match.has_value());
    EXPECT_EQ(lookup.match->version, 2);
    EXPECT_TRUE(lookup.refused.empty());

    NnItsmController fresh{NnItsmParams{}};
    const auto r = recordSession(f.db, f.request(true), fresh, f.telemetry, f.events,
                                 bodyPushing(5, SessionStatus::Completed, "done"));
    ASSERT_TRUE(r.initial_weights.has_value());
    EXPECT_EQ(r.initial_weights->id, second.id);
    EXPECT_EQ(SessionRepository(f.db.connection()).get(r.session_id).initial_weights_id,
              std::optional<std::int64_t>(second.id));
    // The stand-in body did not step the controller: what it saved is what it loaded.
    ASSERT_TRUE(r.saved_weights.has_value());
    EXPECT_EQ(r.saved_weights->version, 3);
    EXPECT_EQ(r.saved_weights->blob, second.blob);
}

TEST(Weights, AMismatchedSetIsRefusedWithTheReasonAndAnOlderMatchOffered) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    NnItsmParams bigger;
    bigger.hidden.M = 7;
    NnItsmController other{bigger};
    WeightsRepository weights(f.db.connection());
    const auto fits =
        weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 0.5), std::nullopt);
    weights.save(f.subject.id, "nn-itsm", other.saveLearnedState(), std::nullopt);

    const auto lookup = weights.latestMatching(f.subject.id, controller);
    ASSERT_EQ(lookup.refused.size(), 1u);
    EXPECT_NE(lookup.refused[0].find("version 2"), std::string::npos) << lookup.refused[0];
    EXPECT_NE(lookup.refused[0].find("shape [7, 5, 5, 5]"), std::string::npos) << lookup.refused[0];
    ASSERT_TRUE(lookup.match.has_value());
    EXPECT_EQ(lookup.match->id, fits.id);

    EXPECT_NE(weightsMismatch(other.saveLearnedState(), controller), "");
    std::vector<std::uint8_t> corrupt = controller.saveLearnedState();
    corrupt[corrupt.size() / 2] ^= 0x5a;
    EXPECT_NE(weightsMismatch(corrupt, controller).find("corrupt"), std::string::npos);
    EXPECT_THROW(weights.save(f.subject.id, "nn-itsm", corrupt, std::nullopt), DbError);
    EXPECT_THROW(
        weights.save(f.subject.id, "slotine-li", controller.saveLearnedState(), std::nullopt),
        DbError);
}

TEST(RecordSession, ArchivedSubjectsGetNoNewSession) {
    Fixture f;
    SubjectRepository(f.db.connection()).setArchived("S2-0001", true);
    SessionRequest r = f.request();
    r.subject = SubjectRepository(f.db.connection()).getByCode("S2-0001");
    NnItsmController controller{NnItsmParams{}};
    EXPECT_THROW(recordSession(f.db, r, controller, f.telemetry, f.events,
                               bodyPushing(1, SessionStatus::Completed, "")),
                 ValidationError);
}

}  // namespace
}  // namespace exo::db
