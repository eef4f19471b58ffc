// The database file removed or replaced while a session records: the recorder notices after
// a commit, stops recording into the lost inode, keeps the session in a rescue file, and
// importRescue brings it back into a database.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <thread>

#include "core/control/nn_itsm_controller.h"
#include "db/account_repository.h"
#include "db/db_error.h"
#include "db/exercise_repository.h"
#include "db/exercise_snapshot.h"
#include "db/rescue_import.h"
#include "db/session_recorder.h"
#include "db/session_repository.h"
#include "db/telemetry_log.h"
#include "db/weights_repository.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

using test::TempDir;

void removeDatabaseFiles(const std::string& path) {
    for (const char* suffix : {"", "-wal", "-shm"}) ::unlink((path + suffix).c_str());
}

RescueHeader headerFor(Database& db, std::int64_t& session_id) {
    SubjectRepository(db.connection()).add(test::subjectS2(), test::deviceLimits());
    RescueHeader h;
    h.subject = SubjectRepository(db.connection()).getByCode("S2-0001");
    h.start.subject_id = h.subject.id;
    h.start.exercise_name = "paper";
    h.start.exercise_snapshot =
        exerciseSnapshotYaml(ExerciseRepository(db.connection()).getByName("paper"));
    h.start.controller_kind = "nn-itsm";
    h.start.config_snapshot = "{}";
    h.start.backend = "sim";
    session_id = SessionRepository(db.connection()).begin(h.start);
    h.database_path = db.path();
    h.session_id = session_id;
    return h;
}

// The feed's side: every sample handed over in order (append() waits while 4 chunks wait
// for their commit: nothing is dropped).
void push(SessionRecorder& recorder, std::uint64_t first, std::uint64_t count) {
    for (std::uint64_t k = first; k < first + count; ++k) recorder.append(test::sampleAt(k));
}

// Waits (without a time limit: the recorder gets there on a loaded machine too) until
// `done` holds; only for what the recorder does whether or not the file moved.
template <typename Done>
void waitFor(Done done) {
    while (!done()) std::this_thread::yield();
}

std::string importError(Database& db, const std::string& path) {
    try {
        importRescue(db, path, test::deviceLimits());
    } catch (const ValidationError& e) {
        return e.what();
    }
    return "";
}

// A recorder run on `path` whose file is swapped by `swap` after 2 committed chunks.
template <typename Swap>
void recordAcrossASwap(TempDir& dir, const std::string& path, Swap swap) {
    std::int64_t id = 0;
    std::optional<RescueHeader> header;
    {
        Database db(path);
        header = headerFor(db, id);
        RecorderOptions options;
        options.rescue = header;
        SessionRecorder recorder(db.openAnotherConnection(), id, options);
        recorder.start();
        push(recorder, 0, 2500);
        waitFor([&] { return recorder.stats().chunks_written >= 2; });
        swap();
        // At most 4 chunks wait for their commit, so after these the recorder has committed
        // the chunk that ends at 3000, after the swap, and checked the file.
        push(recorder, 2500, 6000);
        ASSERT_TRUE(recorder.failed());
        SessionEvent e;
        e.t = 4.2;
        e.code = EventCode::StateChanged;
        std::snprintf(e.message.data(), e.message.size(), "running -> stopping");
        recorder.append(e);
        push(recorder, 8500, 1234);  // the smooth stop: still recorded, in the rescue file
        const RecorderStats stats = recorder.stop();

        EXPECT_TRUE(recorder.fileMoved());
        EXPECT_NE(recorder.failureReason().find("the database file was removed or replaced"),
                  std::string::npos)
            << recorder.failureReason();
        ASSERT_NE(recorder.rescue(), nullptr) << recorder.failureReason();
        const std::string rescue_path = recorder.rescue()->path();
        EXPECT_NE(recorder.failureReason().find(rescue_path), std::string::npos);
        EXPECT_NE(recorder.failureReason().find("import-rescue"), std::string::npos);
        EXPECT_EQ(stats.samples_lost, 0u);
        EXPECT_EQ(stats.samples_rescued, 9734u);  // every sample, before and after the swap
        struct stat st {};
        ASSERT_EQ(::stat(rescue_path.c_str(), &st), 0);
        EXPECT_EQ(st.st_mode & 0777, 0600u);  // health data
        EXPECT_EQ(std::filesystem::path(rescue_path).parent_path(),
                  std::filesystem::path(path).parent_path());
        recorder.rescue()->finish({SessionStatus::Aborted, "stopped", "{}", "{}", {}, {}});
    }
    // Back into a database (a new file at the old path): every sample, the event.
    std::string rescue_path;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
        if (entry.path().string().find(".rescue-") != std::string::npos &&
            entry.path().extension() == ".sqlite")
            rescue_path = entry.path().string();
    }
    ASSERT_FALSE(rescue_path.empty());
    Database target(dir.file("new.sqlite"));
    const RescueImport imported = importRescue(target, rescue_path, test::deviceLimits());
    EXPECT_TRUE(imported.subject_created);
    EXPECT_EQ(imported.subject_code, "S2-0001");
    EXPECT_EQ(imported.lost_session_id, id);
    EXPECT_EQ(imported.samples, 9734);
    const auto back = TelemetryLogReader(target.connection()).readAll(imported.session_id);
    ASSERT_EQ(back.size(), 9734u);
    for (std::uint64_t k = 0; k < back.size(); k += 101)
        test::expectSameSample(back[k], test::sampleAt(k));
    const auto stored_events = TelemetryLogReader(target.connection()).events(imported.session_id);
    ASSERT_EQ(stored_events.size(), 1u);
    EXPECT_EQ(stored_events[0].message, "running -> stopping");
    const SessionRecord row = SessionRepository(target.connection()).get(imported.session_id);
    EXPECT_EQ(row.status, SessionStatus::Aborted);
    EXPECT_EQ(row.exercise_id, ExerciseRepository(target.connection()).getByName("paper").id);
}

}  // namespace

// verifies: RC-32
TEST(DatabaseMoved, RecorderNoticesTheRemovedFileAndKeepsTheSessionInARescueFile) {
    TempDir dir;
    const std::string path = dir.file("clinic.sqlite");
    recordAcrossASwap(dir, path, [&] { removeDatabaseFiles(path); });
}

// verifies: RC-32
TEST(DatabaseMoved, RecorderNoticesAReplacedFileAndLeavesTheNewOneAlone) {
    TempDir dir;
    const std::string path = dir.file("clinic.sqlite");
    const std::string other = dir.file("other.sqlite");
    { Database replacement(other); }
    recordAcrossASwap(dir, path, [&] {
        removeDatabaseFiles(path);
        std::filesystem::rename(other, path);
    });
    Database replacement(path);
    EXPECT_TRUE(SessionRepository(replacement.connection()).list().empty());
    EXPECT_FALSE(SubjectRepository(replacement.connection()).findByCode("S2-0001").has_value());
}

// A rescue file keeps the session's kind and how it ended as data; one whose process died
// before the end imports as interrupted at its log's last t, as the database marks such a
// session; a file written before those columns existed still imports.
// verifies: RC-32
TEST(DatabaseMoved, ARescueKeepsTheKindAndTheEndCauseAndAnUnfinishedOneIsInterrupted) {
    TempDir dir;
    Database db(dir.file("clinic.sqlite"));
    std::int64_t id = 0;
    RescueHeader header = headerFor(db, id);
    header.start.kind = SessionKind::Assessment;
    std::vector<TelemetrySample> samples;
    for (std::uint64_t k = 0; k < 1500; ++k) samples.push_back(test::sampleAt(k));
    EndCause trip(EndCode::SafeState);
    trip.event_code = static_cast<int>(EventCode::TrackingError);
    trip.t = 1.25;
    trip.joint = 1;
    trip.value1 = 0.21;
    trip.value2 = 0.2;
    const SessionEnd tripped{SessionStatus::Aborted, "tracking error", "{}", "{}", trip, {}};
    const auto write = [&](const std::string& name, bool finished) {
        RescueFile file(dir.file(name), header, "the database file was removed (test)");
        file.append(samples, {});
        if (finished) file.finish(tripped);
        return dir.file(name);
    };
    const std::string finished = write("finished.sqlite", true);
    const std::string unfinished = write("unfinished.sqlite", false);
    const std::string older = write("older.sqlite", true);
    {
        // The session row as files before kind and end cause had it.
        Connection c(older, Connection::Mode::ReadWrite);
        c.exec(
            "CREATE TABLE before AS SELECT exercise_name, exercise_snapshot, controller_kind, "
            "config_snapshot, backend, realtime, status, end_reason, timing_json, metrics_json, "
            "user_name FROM rescue_session; DROP TABLE rescue_session; "
            "ALTER TABLE before RENAME TO rescue_session");
    }
    Database target(dir.file("new.sqlite"));
    SessionRepository sessions(target.connection());

    const SessionRecord a =
        sessions.get(importRescue(target, finished, test::deviceLimits()).session_id);
    EXPECT_EQ(a.kind, SessionKind::Assessment);
    EXPECT_EQ(a.status, SessionStatus::Aborted);
    ASSERT_TRUE(a.end_cause.has_value());
    EXPECT_EQ(a.end_cause->code, EndCode::SafeState);
    EXPECT_EQ(a.end_cause->event_code, trip.event_code);
    EXPECT_EQ(a.end_cause->t, 1.25);
    EXPECT_EQ(a.end_cause->joint, std::optional<int>(1));
    EXPECT_EQ(a.end_cause->value1, 0.21);
    EXPECT_EQ(a.end_cause->value2, 0.2);

    const SessionRecord b =
        sessions.get(importRescue(target, unfinished, test::deviceLimits()).session_id);
    EXPECT_EQ(b.kind, SessionKind::Assessment);
    EXPECT_EQ(b.status, SessionStatus::Interrupted);
    ASSERT_TRUE(b.end_cause.has_value());
    EXPECT_EQ(b.end_cause->code, EndCode::Interrupted);
    EXPECT_EQ(b.end_cause->value1, samples.back().t);
    EXPECT_NE(b.end_reason->find("up to t = 1.499 s"), std::string::npos) << *b.end_reason;

    const SessionRecord c =
        sessions.get(importRescue(target, older, test::deviceLimits()).session_id);
    EXPECT_EQ(c.kind, SessionKind::Exercise);
    EXPECT_EQ(c.status, SessionStatus::Aborted);
    EXPECT_FALSE(c.end_cause.has_value());
    EXPECT_NE(c.end_reason->find("tracking error"), std::string::npos) << *c.end_reason;
}

// verifies: RC-32
TEST(DatabaseMoved, ImportRefusesWhatIsNotARescueFile) {
    TempDir dir;
    Database db(dir.file("clinic.sqlite"));
    EXPECT_NE(importError(db, dir.file("missing.sqlite")).find("no rescue file"),
              std::string::npos);
    {
        std::ofstream text(dir.file("notes.txt"));
        text << "not a database at all, but long enough to look like a header............\n";
    }
    EXPECT_NE(importError(db, dir.file("notes.txt")).find("is not a rescue file"),
              std::string::npos)
        << importError(db, dir.file("notes.txt"));
    { Database other(dir.file("other.sqlite")); }
    const std::string database = importError(db, dir.file("other.sqlite"));
    EXPECT_NE(database.find("it is an ExoRehab database"), std::string::npos) << database;
    EXPECT_TRUE(SessionRepository(db.connection()).list().empty());
}

}  // namespace exo::db
