#include <gtest/gtest.h>

#include <vector>

#include "db/rescue_file.h"
#include "db/rescue_import.h"
#include "db/telemetry_log.h"
#include "db/transaction.h"
#include "tests/db/db_test_support.h"
#include "tests/db/engine_fixture.h"

// The rescue of a session whose clinic server went away while it recorded (issue 28 item 5),
// imported into the row the server still has: the rest of the log after the server's own.
namespace exo::db {
namespace {

using RescueOnServer = test::OnServer;

std::vector<TelemetrySample> samples(std::uint64_t first, std::uint64_t count) {
    std::vector<TelemetrySample> out;
    for (std::uint64_t k = first; k < first + count; ++k) out.push_back(test::sampleAt(k));
    return out;
}

// The connection broke after the server had committed a chunk but before the station heard
// so: the recorder put that chunk into the rescue file too. The import keeps the server's and
// skips the rescue's copy, and an event it had already is not stored twice.
// verifies: RC-65
TEST_F(RescueOnServer, AChunkTheServerCommittedBeforeTheLossIsNotStoredTwice) {
    Database db(location());
    const std::int64_t id = test::beginSession(db);
    SessionEvent stop;
    stop.t = 1.5;
    stop.code = EventCode::StateChanged;
    {
        Transaction tx(db.connection());
        TelemetryLogWriter log(db.connection(), id);
        log.appendChunk(samples(0, 1000));
        log.appendChunk(samples(1000, 1000));  // the one the station did not hear committed
        log.appendEvent(stop);
        tx.commit();
    }
    RescueHeader header;
    header.subject = SubjectRepository(db.connection()).getByCode("S2-0001");
    header.start.exercise_name = "paper";
    header.start.controller_kind = "nn-itsm";
    header.start.backend = "sim";
    header.database_path = db.path();
    header.session_id = id;
    const std::string path = rescuePathFor(db.path(), id);
    {
        RescueFile rescue(path, header, "the clinic server went away");
        const std::vector<SessionEvent> events{stop};
        rescue.append(samples(1000, 1000), events);
        rescue.append(samples(2000, 1000), {});
        rescue.append(samples(3000, 500), {});
        rescue.finish(SessionEnd{SessionStatus::Completed, "done", "{}", "{}", {}, {}});
    }
    const RescueImport r = importRescue(db, path, test::deviceLimits());
    EXPECT_TRUE(r.closed_in_place);
    EXPECT_EQ(r.session_id, id);
    EXPECT_EQ(r.samples, 1500);
    EXPECT_EQ(r.chunks, 2);
    EXPECT_EQ(r.events, 0);
    const TelemetryLogReader reader(db.connection());
    EXPECT_EQ(reader.totals(id).samples, 3500);
    std::uint64_t expected = 0;
    bool in_order = true;
    reader.forEachChunk(id, [&](std::span<const TelemetrySample> chunk) {
        for (const TelemetrySample& s : chunk) in_order = in_order && s.cycle == expected++;
    });
    EXPECT_TRUE(in_order);
    EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM session_event"), 1);
    EXPECT_EQ(SessionRepository(db.connection()).find(id)->status, SessionStatus::Completed);
}

}  // namespace
}  // namespace exo::db
