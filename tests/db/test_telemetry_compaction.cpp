// `db compact` (db/telemetry_compaction.h): chunks of layouts 1 and 2 rewritten in layout 3,
// every sample back bit for bit; killed (SIGKILL) inside a batch's transaction and run again,
// nothing lost; a chunk that does not decode left alone and named; the reader naming the
// session and chunk of a damaged one.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <map>

#include "db/db_error.h"
#include "db/session_repository.h"
#include "db/statement.h"
#include "db/telemetry_chunk_codec.h"
#include "db/telemetry_compaction.h"
#include "db/telemetry_log.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

using test::TempDir;

constexpr std::size_t kChunkSamples = 200;

// A database whose sessions' chunks were written by older builds (layouts 1 and 2, as
// their encoder wrote them) and by this one; the samples each session should read back.
struct OldLog {
    TempDir dir;
    std::string path = dir.file("old.sqlite");
    std::map<std::int64_t, std::vector<TelemetrySample>> expected;
    std::int64_t old_chunks = 0;

    explicit OldLog(int chunks_per_session = 6) {
        Database db(path);
        const auto subject =
            SubjectRepository(db.connection()).add(test::subjectS2(), test::deviceLimits());
        Statement insert = db.connection().prepare(
            "INSERT INTO telemetry_chunk (session_id, seq, first_cycle, sample_count, t_first, "
            "t_last, layout_version, data) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
        std::uint64_t k = 0;
        for (int session = 0; session < 2; ++session) {
            SessionStart start;
            start.subject_id = subject;
            start.exercise_name = "paper";
            start.exercise_snapshot = "exercise: {}";
            start.controller_kind = "nn-itsm";
            start.config_snapshot = "{}";
            start.backend = "sim";
            const auto id = SessionRepository(db.connection()).begin(start);
            for (int seq = 0; seq < chunks_per_session; ++seq) {
                // Layout 1, then 2, then this build's: as a file kept across upgrades.
                const std::uint16_t layout = seq < chunks_per_session / 3       ? 1
                                             : seq < 2 * chunks_per_session / 3 ? 2
                                                                                : 3;
                std::vector<TelemetrySample> samples;
                for (std::size_t i = 0; i < kChunkSamples; ++i)
                    samples.push_back(test::sampleAt(k++));
                samples[7].s_norm = -0.0;
                samples[8].w_norm = std::numeric_limits<double>::quiet_NaN();
                const auto blob = encodeTelemetryChunk(samples, layout);
                insert.reset();
                insert.bind(1, id).bind(2, seq).bind(3,
                                                     static_cast<std::int64_t>(samples[0].cycle));
                insert.bind(4, static_cast<std::int64_t>(samples.size()));
                insert.bind(5, samples.front().t).bind(6, samples.back().t).bind(7, layout);
                insert.bind(8, std::span<const std::uint8_t>(blob)).run();
                for (auto& s : samples) {
                    if (layout == 1) s.u_meas = Vec2::Zero();  // layout 1 did not store it
                    expected[id].push_back(s);
                }
                if (layout < 3) ++old_chunks;
            }
        }
    }
    void expectEverySample(Database& db) const {
        for (const auto& [id, samples] : expected) {
            const auto back = TelemetryLogReader(db.connection()).readAll(id);
            ASSERT_EQ(back.size(), samples.size()) << "session " << id;
            for (std::size_t i = 0; i < samples.size(); ++i) {
                ASSERT_TRUE(sameStoredBits(samples[i], back[i])) << "session " << id << " " << i;
            }
        }
    }
};

std::int64_t layoutCount(Database& db, int layout) {
    return db.connection().queryInt("SELECT count(*) FROM telemetry_chunk WHERE layout_version = " +
                                    std::to_string(layout));
}

// verifies: RC-33
TEST(TelemetryCompaction, RewritesOlderLayoutsBitForBitAndOnlyOnce) {
    OldLog log;
    Database db(log.path);
    log.expectEverySample(db);  // read before, as they are
    EXPECT_EQ(chunksToCompact(db.connection()), log.old_chunks);
    CompactionOptions options;
    options.batch_chunks = 3;
    int batches = 0;
    options.after_batch = [&](const CompactionProgress&) { return ++batches, true; };
    const CompactionProgress p = compactTelemetry(db.connection(), options);
    EXPECT_EQ(p.chunks_rewritten, log.old_chunks);
    EXPECT_EQ(p.samples_rewritten, log.old_chunks * static_cast<std::int64_t>(kChunkSamples));
    EXPECT_EQ(p.chunks_left, 0);
    EXPECT_TRUE(p.refused.empty());
    EXPECT_EQ(batches, (log.old_chunks + 2) / 3);
    EXPECT_LT(p.bytes_after, p.bytes_before);
    EXPECT_EQ(chunksToCompact(db.connection()), 0);
    EXPECT_EQ(layoutCount(db, 3), 12);
    log.expectEverySample(db);
    EXPECT_EQ(compactTelemetry(db.connection()).chunks_rewritten, 0);  // nothing left to do
}

// Killed inside its third batch's transaction: the two batches before stay rewritten, the
// third is rolled back, and a second run finishes with every sample as it was.
// verifies: RC-33
TEST(TelemetryCompaction, KilledMidBatchLosesNothingAndResumes) {
    OldLog log(12);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        Database db(log.path);
        CompactionOptions options;
        options.batch_chunks = 2;
        int batch = 0;
        options.before_commit = [&](const CompactionProgress&) {
            if (++batch == 3) raise(SIGSTOP);  // the parent kills it here
        };
        try {
            compactTelemetry(db.connection(), options);
        } catch (...) {
            _exit(2);
        }
        _exit(0);  // not reached: stopped and killed in the third batch
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, WUNTRACED), child);
    ASSERT_TRUE(WIFSTOPPED(status)) << "the compaction ended before its third batch";
    ASSERT_EQ(kill(child, SIGKILL), 0);
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

    Database db(log.path);
    EXPECT_EQ(chunksToCompact(db.connection()), log.old_chunks - 4);  // 2 batches of 2 stayed
    log.expectEverySample(db);                                        // mixed layouts read alike
    const CompactionProgress p = compactTelemetry(db.connection());
    EXPECT_EQ(p.chunks_rewritten, log.old_chunks - 4);
    EXPECT_EQ(chunksToCompact(db.connection()), 0);
    log.expectEverySample(db);
    Statement check = db.connection().prepare("PRAGMA integrity_check");
    ASSERT_TRUE(check.step());
    EXPECT_EQ(check.getText(0), "ok");
}

// verifies: RC-33
TEST(TelemetryCompaction, ChunkThatDoesNotDecodeIsNamedAndLeftAlone) {
    OldLog log;
    Database db(log.path);
    const auto session = log.expected.begin()->first;
    db.connection().exec(
        "UPDATE telemetry_chunk SET data = substr(data, 1, 40) WHERE session_id = " +
        std::to_string(session) + " AND seq = 1");
    const CompactionProgress p = compactTelemetry(db.connection());
    ASSERT_EQ(p.refused.size(), 1u);
    EXPECT_NE(p.refused[0].find("session " + std::to_string(session) + ", chunk 1:"),
              std::string::npos)
        << p.refused[0];
    EXPECT_EQ(p.chunks_rewritten, log.old_chunks - 1);
    EXPECT_EQ(chunksToCompact(db.connection()), 1);
}

std::vector<std::uint8_t> chunkData(Database& db, std::int64_t session, int seq) {
    Statement st = db.connection().prepare(
        "SELECT data FROM telemetry_chunk WHERE session_id = ? AND seq = ?");
    st.bind(1, session).bind(2, seq);
    EXPECT_TRUE(st.step());
    return st.getBlob(0);
}
void setChunkData(Database& db, std::int64_t session, int seq, std::span<const std::uint8_t> data) {
    Statement st = db.connection().prepare(
        "UPDATE telemetry_chunk SET data = ? WHERE session_id = ? AND seq = ?");
    st.bind(1, data).bind(2, session).bind(3, seq).run();
}

// verifies: RC-33
TEST(TelemetryLogReader, DamagedChunkIsRefusedNamingSessionAndChunk) {
    OldLog log;
    Database db(log.path);
    compactTelemetry(db.connection());
    const auto session = log.expected.rbegin()->first;
    const auto good = chunkData(db, session, 4);
    auto truncated = good;
    truncated.resize(good.size() - 3);
    auto corrupt = good;
    corrupt[good.size() / 2] ^= 0x10;
    for (const auto& damaged : {truncated, corrupt}) {
        setChunkData(db, session, 4, damaged);
        try {
            TelemetryLogReader(db.connection()).readAll(session);
            ADD_FAILURE() << damaged.size() << " bytes: read without an error";
        } catch (const DbError& e) {
            EXPECT_NE(std::string(e.what()).find("session " + std::to_string(session) +
                                                 ", chunk 4: telemetry chunk is corrupt"),
                      std::string::npos)
                << e.what();
        }
    }
    setChunkData(db, session, 4, good);
    log.expectEverySample(db);
}

}  // namespace
}  // namespace exo::db
