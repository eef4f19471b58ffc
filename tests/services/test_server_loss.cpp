#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "core/control/nn_itsm_controller.h"
#include "db/audit_log.h"
#include "db/exercise_repository.h"
#include "db/session_locks.h"
#include "db/telemetry_log.h"
#include "services/records/pending_rescues.h"
#include "services/session/session_recording.h"
#include "tests/db/db_test_support.h"
#include "tests/db/engine_fixture.h"

// A clinic server that goes away while a session records (issue 28 item 5): the session goes
// on into a rescue file in the station's data folder, takes its lock again when the server is
// back, and its rest comes into the same row, with nothing lost and the audit chain whole.
namespace exo::services {
namespace {

using namespace db;

class ServerLossOnServer : public db::test::OnServer {
  protected:
    void SetUp() override {
        db::test::OnServer::SetUp();
        if (IsSkipped()) return;
        db_.emplace(location());
        SubjectRepository(db_->connection()).add(db::test::subjectS2(), db::test::deviceLimits());
        request_.subject = SubjectRepository(db_->connection()).getByCode("S2-0001");
        request_.exercise = ExerciseRepository(db_->connection()).getByName("paper");
        request_.config_snapshot = "controller:\n  kind: nn-itsm\n";
        request_.backend = "sim";
        request_.recorder.relock =
            SessionLockRequest{request_.subject.id, request_.subject.code, {}};
    }
    void TearDown() override {
        if (!server().running()) server().start();  // for the next test
    }

    // Whether some station holds the subject's lock, seen from a connection of its own.
    bool lockHeldElsewhere() {
        Connection other(location(), Connection::Mode::ReadWrite);
        return subjectLockHeld(other, request_.subject.id);
    }

    std::optional<Database> db_;
    SessionRequest request_;
    TelemetryRing telemetry_{8192};
    EventRing events_{64};
};

// Pushes samples [first, first + count) a second at a time, drained as the supervising thread
// does, `between` called after each second.
template <typename Between>
void pushSeconds(TelemetryRing& t, RecordingFeed& feed, std::uint64_t first, std::uint64_t count,
                 Between between) {
    for (std::uint64_t k = first; k < first + count; ++k) {
        t.push(db::test::sampleAt(k));
        if ((k + 1) % 1000 == 0) {
            feed.drain();
            between();
        }
    }
    feed.drain();
}

// verifies: RC-65
TEST_F(ServerLossOnServer, TheSessionGoesOnAndItsRestComesIntoTheSameRowOnceTheServerIsBack) {
    NnItsmController controller{NnItsmParams{}};
    bool relocked_seen = false;
    const SessionBody body = [&](Controller&, TelemetryRing& t, EventRing&, RecordingFeed& feed) {
        pushSeconds(t, feed, 0, 3000, [] {});
        while (feed.stats().chunks_written < 3) std::this_thread::yield();
        server().stop();
        // The recorder finds the server gone at its next commit and goes on in a rescue file:
        // the session is never told to stop.
        pushSeconds(t, feed, 3000, 4000, [&] { EXPECT_FALSE(feed.failed()); });
        server().start();
        // At one of its tries, 2 s apart, the lock is held again (a chunk each 0.2 s here, as
        // a loaded machine may pace it; 60 s at most).
        std::uint64_t k = 7000;
        for (int chunk = 0; chunk < 300 && !relocked_seen; ++chunk, k += 1000) {
            pushSeconds(t, feed, k, 1000, [] {});
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            relocked_seen = lockHeldElsewhere();
        }
        pushSeconds(t, feed, k, 1500, [] {});
        EXPECT_FALSE(feed.failed());
        SessionOutcome out;
        out.status = SessionStatus::Completed;
        out.end_reason = "done";
        return out;
    };
    RecordedSession r = recordSession(*db_, request_, controller, telemetry_, events_, body);
    EXPECT_TRUE(relocked_seen) << "the session's lock was not taken again";
    EXPECT_EQ(r.status, SessionStatus::Completed) << r.end_reason;
    ASSERT_TRUE(r.server_loss.lost);
    EXPECT_TRUE(r.server_loss.back);
    EXPECT_TRUE(r.server_loss.relocked) << r.server_loss.relock_refused;
    EXPECT_GE(r.server_loss.at_t, 3.0);
    ASSERT_FALSE(r.rescue_path.empty());
    EXPECT_EQ(r.recorder.samples_lost, 0u);
    const std::uint64_t pushed = r.recorder.samples_written + r.recorder.samples_rescued;
    EXPECT_GE(pushed, 8500u);
    EXPECT_FALSE(r.saved_weights.has_value());  // in the rescue file, not yet on the server

    ASSERT_TRUE(db_->reconnectIfLost());
    const auto imports =
        records::importPendingRescues(db_->connection(), AuditUser{}, db::test::deviceLimits());
    ASSERT_EQ(imports.size(), 1u);
    ASSERT_TRUE(imports[0].imported.has_value()) << imports[0].error;
    EXPECT_TRUE(imports[0].imported->closed_in_place);
    EXPECT_EQ(imports[0].imported->session_id, r.session_id);
    EXPECT_TRUE(imports[0].imported->weights_version.has_value());
    EXPECT_TRUE(std::filesystem::exists(imports[0].moved_to));
    EXPECT_FALSE(std::filesystem::exists(r.rescue_path));
    EXPECT_TRUE(records::pendingRescues(db_->path()).empty());

    // One row, every cycle once, in order.
    Connection& c = db_->connection();
    EXPECT_EQ(c.queryInt("SELECT count(*) FROM session"), 1);
    const auto row = SessionRepository(c).find(r.session_id);
    ASSERT_TRUE(row.has_value());
    EXPECT_EQ(row->status, SessionStatus::Completed);
    std::uint64_t expected = 0;
    bool in_order = true;
    TelemetryLogReader(c).forEachChunk(r.session_id, [&](std::span<const TelemetrySample> chunk) {
        for (const TelemetrySample& s : chunk) in_order = in_order && s.cycle == expected++;
    });
    EXPECT_TRUE(in_order);
    EXPECT_EQ(expected, pushed);
    const AuditVerification v = audit::verify(c);
    EXPECT_TRUE(v.ok) << v.problem;
}

// verifies: RC-65
TEST_F(ServerLossOnServer, AServerStillAwayAtTheEndLeavesTheRescuePendingForTheNextImport) {
    NnItsmController controller{NnItsmParams{}};
    const SessionBody body = [&](Controller&, TelemetryRing& t, EventRing&, RecordingFeed& feed) {
        pushSeconds(t, feed, 0, 2000, [] {});
        while (feed.stats().chunks_written < 2) std::this_thread::yield();
        server().stop();
        pushSeconds(t, feed, 2000, 2500, [] {});
        SessionOutcome out;
        out.status = SessionStatus::Completed;
        out.end_reason = "done";
        return out;
    };
    RecordedSession r = recordSession(*db_, request_, controller, telemetry_, events_, body);
    ASSERT_TRUE(r.server_loss.lost);
    EXPECT_FALSE(r.server_loss.back);
    EXPECT_EQ(r.status, SessionStatus::Completed);
    EXPECT_THROW(db_->reconnectIfLost(), DbError);  // still away
    server().start();
    EXPECT_EQ(records::pendingRescues(db_->path()), std::vector<std::string>{r.rescue_path});
    ASSERT_TRUE(db_->reconnectIfLost());
    const auto imports =
        records::importPendingRescues(db_->connection(), AuditUser{}, db::test::deviceLimits());
    ASSERT_EQ(imports.size(), 1u);
    ASSERT_TRUE(imports[0].imported.has_value()) << imports[0].error;
    EXPECT_EQ(TelemetryLogReader(db_->connection()).totals(r.session_id).samples, 4500);
    EXPECT_TRUE(
        records::importPendingRescues(db_->connection(), AuditUser{}, db::test::deviceLimits())
            .empty());
}

}  // namespace
}  // namespace exo::services
