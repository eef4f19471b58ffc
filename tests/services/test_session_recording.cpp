#include <gtest/gtest.h>

#include <unistd.h>

#include <limits>
#include <thread>

#include "core/control/learned_state_blob.h"
#include "core/control/nn_itsm_controller.h"
#include "db/account_repository.h"
#include "db/db_error.h"
#include "db/exercise_repository.h"
#include "db/exercise_snapshot.h"
#include "db/rescue_import.h"
#include "db/telemetry_log.h"
#include "services/session/session_recording.h"
#include "tests/db/db_test_support.h"

// The recorded session's order of steps (services/session/session_recording.h) against a
// stand-in runtime: the weights it starts from, its row, its log, its end, what it learned.
namespace exo::services {
namespace {

using namespace db;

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

    SessionRequest request(bool reuse = false) { return request(WeightsChoice::reuse(reuse)); }
    SessionRequest request(WeightsChoice weights) {
        SessionRequest r;
        r.subject = subject;
        r.exercise = ExerciseRepository(db.connection()).getByName("paper");
        r.config_snapshot = "controller:\n  kind: nn-itsm\n";
        r.backend = "sim";
        r.weights = weights;
        return r;
    }
    // A session row of this subject that ended with `status`; returns its id.
    std::int64_t sessionEnded(SessionStatus status) {
        SessionRepository sessions(db.connection());
        SessionStart start;
        start.subject_id = subject.id;
        start.exercise_name = "paper";
        start.controller_kind = "nn-itsm";
        start.backend = "sim";
        const auto id = sessions.begin(start);
        sessions.finish(id, {status, "stand-in", "{}", "{}", {}, {}});
        return id;
    }
    std::int64_t sessionCount() { return db.connection().queryInt("SELECT count(*) FROM session"); }
};

// A stand-in runtime: `n` samples, then the given end.
SessionBody bodyPushing(std::uint64_t n, SessionStatus status, std::string reason) {
    return [=](Controller&, TelemetryRing& t, EventRing&, RecordingFeed& feed) {
        for (std::uint64_t k = 0; k < n; ++k) {
            if (t.readAvailable() > 4000) feed.drain();  // as the supervising thread does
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

// Metrics built on the feed's thread are taken once it has drained the rings.
TEST(RecordSession, MetricsAfterRecordingSeeEverySample) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    std::uint64_t seen = 0;
    SessionRequest request = f.request();
    request.feed.on_sample = [&seen](const TelemetrySample&) { ++seen; };
    const auto push = bodyPushing(2345, SessionStatus::Completed, "done");
    const SessionBody body = [&](Controller& c, TelemetryRing& t, EventRing& e,
                                 RecordingFeed& feed) {
        SessionOutcome out = push(c, t, e, feed);
        out.metrics_after_recording = [&seen] {
            return "{\"samples\": " + std::to_string(seen) + "}";
        };
        return out;
    };
    const auto r = recordSession(f.db, request, controller, f.telemetry, f.events, body);
    EXPECT_EQ(SessionRepository(f.db.connection()).get(r.session_id).metrics_json,
              std::optional<std::string>(R"({"samples": 2345})"));
}

TEST(RecordSession, AbortedSessionsKeepTheirReasonAndTheirWeightsMarkedAsAborted) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    const auto r = recordSession(f.db, f.request(), controller, f.telemetry, f.events,
                                 bodyPushing(10, SessionStatus::Aborted, "emergency stop"));
    EXPECT_EQ(r.status, SessionStatus::Aborted);
    ASSERT_TRUE(r.saved_weights.has_value());
    EXPECT_EQ(r.saved_weights->session_id, std::optional<std::int64_t>(r.session_id));
    EXPECT_EQ(r.saved_weights->session_status, SessionStatus::Aborted);
    EXPECT_FALSE(r.saved_weights->fromFinishedSession());
    EXPECT_EQ(SessionRepository(f.db.connection()).get(r.session_id).end_reason,
              std::optional<std::string>("emergency stop"));
    const auto thrower = [](Controller&, TelemetryRing&, EventRing&,
                            RecordingFeed&) -> SessionOutcome {
        throw std::runtime_error("drive 2 did not enable");
    };
    const auto failed =
        recordSession(f.db, f.request(), controller, f.telemetry, f.events, thrower);
    EXPECT_EQ(failed.status, SessionStatus::Aborted);
    EXPECT_EQ(failed.end_reason, "the runtime failed: drive 2 did not enable");
    const auto stored = SessionRepository(f.db.connection()).get(failed.session_id).end_cause;
    ASSERT_TRUE(stored.has_value());
    EXPECT_EQ(stored->code, EndCode::RuntimeFailed);
}

std::vector<std::uint8_t> stateWithValue(const Controller& c, double value) {
    LearnedState s = decodeLearnedState(c.saveLearnedState());
    for (auto& v : s.values) v = value;
    return encodeLearnedState(s);
}

// verifies: RC-29
TEST(Weights, LatestMatchingSetIsLoadedAndVersionsCount) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    WeightsRepository weights(f.db.connection());
    weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 0.125),
                 f.sessionEnded(SessionStatus::Completed));
    const auto second = weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 0.25),
                                     f.sessionEnded(SessionStatus::Completed));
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

// verifies: RC-28 RC-29
TEST(Weights, AMismatchedSetIsRefusedWithTheReasonAndAnOlderMatchOffered) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    NnItsmParams bigger;
    bigger.hidden.M = 7;
    NnItsmController other{bigger};
    WeightsRepository weights(f.db.connection());
    const auto fits = weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 0.5),
                                   f.sessionEnded(SessionStatus::Completed));
    weights.save(f.subject.id, "nn-itsm", other.saveLearnedState(),
                 f.sessionEnded(SessionStatus::Completed));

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

// Aborted, interrupted and rescued (imported: aborted) sessions' sets are kept, and so is
// one from no session, but --reuse-weights and the GUI's offer take the latest completed.
// verifies: RC-29
TEST(Weights, OnlyACompletedSessionsSetIsOfferedByDefault) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    WeightsRepository weights(f.db.connection());
    const auto completed = f.sessionEnded(SessionStatus::Completed);
    const auto offered =
        weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 0.5), completed);
    const auto aborted = weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 0.75),
                                      f.sessionEnded(SessionStatus::Aborted));
    const auto interrupted =
        weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 0.875),
                     f.sessionEnded(SessionStatus::Interrupted));
    const auto orphan =
        weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 1.0), std::nullopt);
    EXPECT_EQ(orphan.version, 4);
    EXPECT_FALSE(orphan.session_status.has_value());
    EXPECT_EQ(interrupted.session_status, SessionStatus::Interrupted);

    const WeightsLookup lookup = weights.latestMatching(f.subject.id, controller);
    ASSERT_TRUE(lookup.match.has_value());
    EXPECT_EQ(lookup.match->id, offered.id);
    EXPECT_TRUE(lookup.match->fromFinishedSession());
    EXPECT_TRUE(lookup.refused.empty());
    ASSERT_EQ(lookup.unfinished.size(), 3u);  // newest first
    EXPECT_EQ(lookup.unfinished[0].id, orphan.id);
    EXPECT_EQ(lookup.unfinished[1].id, interrupted.id);
    EXPECT_EQ(lookup.unfinished[2].id, aborted.id);

    // --reuse-weights: the completed session's set, named with its session.
    NnItsmController fresh{NnItsmParams{}};
    const auto r =
        recordSession(f.db, f.request(WeightsChoice::latestCompleted()), fresh, f.telemetry,
                      f.events, bodyPushing(5, SessionStatus::Completed, "done"));
    ASSERT_TRUE(r.initial_weights.has_value());
    EXPECT_EQ(r.initial_weights->id, offered.id);
    EXPECT_EQ(r.initial_weights->session_id, std::optional<std::int64_t>(completed));
    EXPECT_EQ(r.initial_weights->session_status, SessionStatus::Completed);
    EXPECT_EQ(r.weights_unfinished.size(), 3u);
    EXPECT_EQ(fresh.saveLearnedState(), offered.blob);

    // With no completed session's set at all: from scratch, nothing loaded.
    Fixture g;
    WeightsRepository(g.db.connection())
        .save(g.subject.id, "nn-itsm", stateWithValue(controller, 0.5),
              g.sessionEnded(SessionStatus::Aborted));
    NnItsmController scratch{NnItsmParams{}};
    const auto blank = scratch.saveLearnedState();
    const auto s = recordSession(g.db, g.request(true), scratch, g.telemetry, g.events,
                                 bodyPushing(5, SessionStatus::Completed, "done"));
    EXPECT_FALSE(s.initial_weights.has_value());
    EXPECT_EQ(s.weights_unfinished.size(), 1u);
    EXPECT_EQ(SessionRepository(g.db.connection()).get(s.session_id).initial_weights_id,
              std::nullopt);
    ASSERT_TRUE(s.saved_weights.has_value());
    EXPECT_EQ(s.saved_weights->blob, blank);
}

// An unfinished session's set is used when that session is named, and marked as such.
// verifies: RC-29
TEST(Weights, AnUnfinishedSessionsSetCanBeChosenOnPurpose) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    WeightsRepository weights(f.db.connection());
    weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 0.5),
                 f.sessionEnded(SessionStatus::Completed));
    const auto aborted_id = f.sessionEnded(SessionStatus::Aborted);
    const auto aborted =
        weights.save(f.subject.id, "nn-itsm", stateWithValue(controller, 0.75), aborted_id);

    NnItsmController fresh{NnItsmParams{}};
    const auto r =
        recordSession(f.db, f.request(WeightsChoice::fromSession(aborted_id)), fresh, f.telemetry,
                      f.events, bodyPushing(5, SessionStatus::Completed, "done"));
    ASSERT_TRUE(r.initial_weights.has_value());
    EXPECT_EQ(r.initial_weights->id, aborted.id);
    EXPECT_EQ(r.initial_weights->session_status, SessionStatus::Aborted);
    EXPECT_FALSE(r.initial_weights->fromFinishedSession());
    EXPECT_EQ(SessionRepository(f.db.connection()).get(r.session_id).initial_weights_id,
              std::optional<std::int64_t>(aborted.id));
    EXPECT_EQ(fresh.saveLearnedState(), aborted.blob);
}

// verifies: RC-29
TEST(Weights, ANamedSessionThatCannotGiveWeightsOpensNoSession) {
    Fixture f;
    NnItsmController controller{NnItsmParams{}};
    SubjectRepository subjects(f.db.connection());
    Subject other = test::subjectS2();
    other.code = "S3-0001";
    subjects.add(other, test::deviceLimits());
    SessionRepository sessions(f.db.connection());
    SessionStart start;
    start.subject_id = subjects.getByCode("S3-0001").id;
    start.exercise_name = "paper";
    start.controller_kind = "nn-itsm";
    const auto others = sessions.begin(start);
    sessions.finish(others, {SessionStatus::Completed, "done", "{}", "{}", {}, {}});
    WeightsRepository(f.db.connection())
        .save(start.subject_id, "nn-itsm", controller.saveLearnedState(), others);
    const auto without = f.sessionEnded(SessionStatus::Interrupted);
    const auto before = f.sessionCount();

    const auto refusal = [&](std::int64_t id) {
        try {
            recordSession(f.db, f.request(WeightsChoice::fromSession(id)), controller, f.telemetry,
                          f.events, bodyPushing(1, SessionStatus::Completed, ""));
        } catch (const ValidationError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(refusal(99).find("no session with id 99"), std::string::npos) << refusal(99);
    EXPECT_NE(refusal(others).find("is of subject S3-0001, not S2-0001"), std::string::npos)
        << refusal(others);
    EXPECT_NE(refusal(without).find("(interrupted) stored no learned weights"), std::string::npos)
        << refusal(without);
    EXPECT_EQ(f.sessionCount(), before);
}

// A controller that learned a NaN: what it would save.
class NanLearner final : public Controller {
  public:
    std::string_view kind() const noexcept override { return inner_.kind(); }
    void reset() noexcept override { inner_.reset(); }
    ControlOutput step(const ControlInput& in) noexcept override { return inner_.step(in); }
    std::span<const double> parameters() const noexcept override { return inner_.parameters(); }
    std::string_view parameterLabel() const noexcept override { return inner_.parameterLabel(); }
    std::vector<std::uint8_t> saveLearnedState() const override {
        LearnedState s = decodeLearnedState(inner_.saveLearnedState());
        s.values[2] = std::numeric_limits<double>::quiet_NaN();
        return encodeLearnedState(s);
    }
    void loadLearnedState(std::span<const std::uint8_t> blob) override {
        inner_.loadLearnedState(blob);
    }
    void clearLearnedState() noexcept override { inner_.clearLearnedState(); }

  private:
    NnItsmController inner_{NnItsmParams{}};
};

// verifies: RC-5
TEST(Weights, ANonFiniteValueIsNeverSaved) {
    Fixture f;
    NanLearner controller;
    const auto nan_blob = controller.saveLearnedState();
    EXPECT_NE(nonFiniteWeights(nan_blob).find("value 3 of"), std::string::npos)
        << nonFiniteWeights(nan_blob);
    LearnedState inf = decodeLearnedState(nan_blob);
    inf.values[2] = 0.0;
    inf.values.back() = -std::numeric_limits<double>::infinity();
    EXPECT_NE(nonFiniteWeights(encodeLearnedState(inf)).find("is -inf"), std::string::npos);
    inf.values.back() = 1.0;
    EXPECT_EQ(nonFiniteWeights(encodeLearnedState(inf)), "");

    WeightsRepository weights(f.db.connection());
    try {
        weights.save(f.subject.id, "nn-itsm", nan_blob, std::nullopt);
        ADD_FAILURE() << "a NaN was stored";
    } catch (const DbError& e) {
        EXPECT_NE(std::string(e.what()).find("value 3 of"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("only finite values"), std::string::npos) << e.what();
    }
    for (const SessionStatus end : {SessionStatus::Completed, SessionStatus::Aborted}) {
        const auto r = recordSession(f.db, f.request(), controller, f.telemetry, f.events,
                                     bodyPushing(5, end, "done"));
        EXPECT_EQ(r.status, end);  // the session itself closes as it ended
        EXPECT_FALSE(r.saved_weights.has_value());
        EXPECT_NE(r.weights_not_saved.find("is nan"), std::string::npos) << r.weights_not_saved;
        EXPECT_EQ(SessionRepository(f.db.connection()).get(r.session_id).status, end);
    }
    EXPECT_TRUE(weights.list(f.subject.id).empty());
}

// verifies: RC-40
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
}  // namespace exo::services

namespace exo::services {

using namespace db;

// A session that ran but whose row cannot be closed (here a trigger refuses the update, as a
// full disk would): nothing is thrown at the caller as if it had not run; it says what
// happened, and its end, log and learned weights are kept in the rescue file, from which
// import-rescue brings them back (issue 27).
TEST(RecordSession, ASessionThatCannotBeClosedKeepsItsWeightsInTheRescueFile) {
    Fixture f;
    f.db.connection().exec(
        "CREATE TRIGGER refuse_the_close BEFORE UPDATE OF status ON session "
        "BEGIN SELECT RAISE(ABORT, 'database or disk is full'); END");
    NnItsmController controller{NnItsmParams{}};
    const RecordedSession r = recordSession(f.db, f.request(), controller, f.telemetry, f.events,
                                            bodyPushing(2500, SessionStatus::Completed, "done"));
    EXPECT_NE(r.close_error.find("could not be closed in the file"), std::string::npos)
        << r.close_error;
    EXPECT_NE(r.close_error.find("disk is full"), std::string::npos) << r.close_error;
    EXPECT_FALSE(r.saved_weights.has_value());
    ASSERT_FALSE(r.rescue_path.empty()) << r.close_error;
    f.db.connection().exec("DROP TRIGGER refuse_the_close");
    const RescueImport back = importRescue(f.db, r.rescue_path, test::deviceLimits());
    EXPECT_EQ(back.status, "completed");
    EXPECT_EQ(back.samples, 2500);
    ASSERT_TRUE(back.weights_version.has_value()) << back.weights_refused;
}

namespace {

void removeDatabaseFiles(const std::string& path) {
    for (const char* suffix : {"", "-wal", "-shm"}) ::unlink((path + suffix).c_str());
}

// The stand-in runtime's samples, drained through the feed as the supervising thread does
// (whenever 1000 wait, and at the end), so the recorder has been handed every one.
void pushDraining(TelemetryRing& t, RecordingFeed& feed, std::uint64_t first, std::uint64_t count) {
    for (std::uint64_t k = first; k < first + count; ++k) {
        if (t.readAvailable() >= 1000) feed.drain();
        t.push(test::sampleAt(k));
    }
    feed.drain();
}

// Waits (without a time limit: the recorder gets there on a loaded machine too) until
// `done` holds.
template <typename Done>
void waitFor(Done done) {
    while (!done()) std::this_thread::yield();
}

}  // namespace

// The database file removed while the session records: the recorder fails, the session ends
// early, its log, events, end and weights are in the rescue file, and importRescue brings
// them back.
// verifies: RC-32
TEST(DatabaseMoved, RecordSessionEndsEarlyAndRescuesTheLogAndTheWeights) {
    TempDir dir;
    const std::string path = dir.file("clinic.sqlite");
    NnItsmController controller{NnItsmParams{}};
    RecordedSession r;
    {
        Database db(path);
        SubjectRepository(db.connection()).add(test::subjectS2(), test::deviceLimits());
        SessionRequest request;
        request.subject = SubjectRepository(db.connection()).getByCode("S2-0001");
        request.exercise = ExerciseRepository(db.connection()).getByName("paper");
        request.config_snapshot = "{}";
        request.backend = "sim";
        AccountRow anna;
        anna.user_name = "anna";
        anna.display_name = "Anna";
        anna.role = "therapist";
        request.user = AuditUser{AccountRepository(db.connection()).insert(anna), "anna"};
        TelemetryRing telemetry(8192);
        EventRing events(16);
        const SessionBody body = [&](Controller&, TelemetryRing& t, EventRing&,
                                     RecordingFeed& feed) {
            pushDraining(t, feed, 0, 2200);
            waitFor([&] { return feed.stats().chunks_written >= 2; });
            removeDatabaseFiles(path);
            // The runtime goes on until the recorder says stop, then stops smoothly.
            // By then the recorder has committed a chunk after the removal: at most 4 chunks
            // wait for their commit, so handing over the one that ends at 8000 waited for
            // the one that ends at 3000 to be stored (and the file checked).
            pushDraining(t, feed, 2200, 6000);
            EXPECT_TRUE(feed.failed());
            pushDraining(t, feed, 8200, 500);
            SessionOutcome out;
            out.status = SessionStatus::Completed;
            out.end_reason = "stopped because recording failed";
            return out;
        };
        r = recordSession(db, request, controller, telemetry, events, body);
    }
    // The application stopped it itself (its record was gone): ended early, not aborted.
    EXPECT_EQ(r.status, SessionStatus::EndedEarly);
    ASSERT_TRUE(r.end_cause.has_value());
    EXPECT_EQ(r.end_cause->code, EndCode::RecordingFailed);
    EXPECT_TRUE(r.file_moved);
    EXPECT_FALSE(r.saved_weights.has_value());  // not into the lost file
    EXPECT_NE(r.end_reason.find("the database file was removed or replaced"), std::string::npos)
        << r.end_reason;
    ASSERT_FALSE(r.rescue_path.empty());
    EXPECT_EQ(r.recorder.samples_rescued, 8700u);

    Database fresh(path);  // the path again: a new, empty database
    EXPECT_TRUE(SessionRepository(fresh.connection()).list().empty());
    const RescueImport imported = importRescue(fresh, r.rescue_path, test::deviceLimits());
    EXPECT_EQ(static_cast<std::uint64_t>(imported.samples), r.recorder.samples_rescued);
    ASSERT_TRUE(imported.weights_version.has_value()) << imported.weights_refused;
    EXPECT_EQ(*imported.weights_version, 1);
    const SessionRecord row = SessionRepository(fresh.connection()).get(imported.session_id);
    EXPECT_EQ(row.status, SessionStatus::EndedEarly);  // as it ended
    EXPECT_NE(row.end_reason->find("removed or replaced"), std::string::npos);
    EXPECT_NE(row.end_reason->find("imported from the rescue file"), std::string::npos);
    const auto weights = WeightsRepository(fresh.connection()).list(row.subject_id);
    ASSERT_EQ(weights.size(), 1u);
    EXPECT_EQ(weights[0].blob, controller.saveLearnedState());
    EXPECT_EQ(weights[0].session_id, std::optional<std::int64_t>(imported.session_id));
    // Imported twice: a second session and the next weights version, nothing overwritten.
    const RescueImport again = importRescue(fresh, r.rescue_path, test::deviceLimits());
    EXPECT_NE(again.session_id, imported.session_id);
    EXPECT_FALSE(again.subject_created);
    EXPECT_EQ(again.weights_version, std::optional<int>(2));
    // Who ran it travels in the rescue file: the session is theirs where the account exists.
    EXPECT_EQ(imported.run_by, "anna");
    EXPECT_FALSE(imported.run_by_found);
    EXPECT_EQ(row.user_id, kBeforeAccountsUserId);
    AccountRow anna;
    anna.user_name = "anna";
    anna.display_name = "Anna";
    anna.role = "therapist";
    AccountRepository(fresh.connection()).insert(anna);
    const RescueImport theirs = importRescue(fresh, r.rescue_path, test::deviceLimits());
    EXPECT_TRUE(theirs.run_by_found);
    EXPECT_EQ(SessionRepository(fresh.connection()).get(theirs.session_id).user_name, "anna");
}

}  // namespace exo::services
