// The session's feed: the live consumers get every sample before, and whatever, the database
// does with it; a paced session's feed never waits on the disk.
#include <gtest/gtest.h>

#include <cstdint>

#include "db/session_repository.h"
#include "db/telemetry_log.h"
#include "services/session/recording_feed.h"
#include "tests/db/db_test_support.h"

namespace exo::services {
namespace {

// Another station's writer holds the file's write lock, so no chunk can be committed: the
// consumers still see all 5000 samples at once, the drain comes back, and the recorder keeps
// two chunks waiting and drops the rest (counted) instead of holding the session up.
TEST(RecordingFeed, TheConsumersSeeEverySampleWhileTheDiskIsHeldUp) {
    db::test::TempDir dir;
    db::Database database(dir.file("db.sqlite"));
    const std::int64_t id = db::test::beginSession(database);
    db::Connection blocker = database.openAnotherConnection();
    blocker.exec("BEGIN IMMEDIATE");

    db::RecorderOptions options;
    options.wait_when_behind = false;  // a paced session
    options.max_pending_chunks = 2;
    db::SessionRecorder recorder(database.openAnotherConnection(), id, options);
    recorder.start();
    TelemetryRing telemetry(8192);
    EventRing events(16);
    std::uint64_t seen = 0;
    FeedCallbacks callbacks;
    callbacks.on_sample = [&seen](const TelemetrySample&) { ++seen; };
    RecordingFeed feed(telemetry, events, callbacks, &recorder);
    for (std::uint64_t k = 0; k < 5000; ++k) telemetry.push(db::test::sampleAt(k));

    EXPECT_TRUE(feed.drain());
    EXPECT_EQ(seen, 5000u);
    EXPECT_EQ(recorder.stats().samples_written, 0u);  // the lock is still held
    EXPECT_EQ(telemetry.readAvailable(), 0u);

    blocker.exec("ROLLBACK");
    const db::RecorderStats stats = recorder.stop();
    // One chunk in its commit, two waiting: the other two are lost, and said so.
    EXPECT_EQ(stats.samples_written + stats.samples_lost, 5000u);
    EXPECT_GE(stats.samples_lost, 2000u);
    EXPECT_EQ(static_cast<std::uint64_t>(
                  db::TelemetryLogReader(database.connection()).totals(id).samples),
              stats.samples_written);
}

// A free-running session's feed waits for the disk instead: nothing is lost.
TEST(RecordingFeed, AFreeRunningSessionsFeedWaitsForTheDiskAndLosesNothing) {
    db::test::TempDir dir;
    db::Database database(dir.file("db.sqlite"));
    const std::int64_t id = db::test::beginSession(database);
    db::RecorderOptions options;
    options.max_pending_chunks = 1;
    db::SessionRecorder recorder(database.openAnotherConnection(), id, options);
    recorder.start();
    TelemetryRing telemetry(2048);
    EventRing events(16);
    std::uint64_t seen = 0;
    FeedCallbacks callbacks;
    callbacks.on_sample = [&seen](const TelemetrySample&) { ++seen; };
    RecordingFeed feed(telemetry, events, callbacks, &recorder);
    for (std::uint64_t k = 0; k < 12345; ++k) {
        if (telemetry.readAvailable() >= 2000) feed.drain();  // as the loop waits for room
        ASSERT_TRUE(telemetry.push(db::test::sampleAt(k)));
    }
    feed.drain();
    const db::RecorderStats stats = recorder.stop();
    EXPECT_EQ(seen, 12345u);
    EXPECT_EQ(stats.samples_written, 12345u);
    EXPECT_EQ(stats.samples_lost, 0u);
    EXPECT_EQ(feed.stats().telemetry_dropped, 0u);
}

}  // namespace
}  // namespace exo::services
