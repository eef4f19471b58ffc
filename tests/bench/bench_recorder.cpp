// The session recorder: how many samples per second it commits (the runtime makes
// 1000; the target is at least 50 times that), on an SQLite file and on a PostgreSQL server
// of the benchmark's own (a clinic server, issue 28: at least 50 times there too), and how
// many bytes a 10-minute session takes in the file. Also the Subjects page's list of 1,000
// subjects, on both engines. The telemetry is a real session (free-running (NN-ITSM, subject s2,
// the paper's protocol), so the compression figures are those of real signals.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "core/config/controller_factory.h"
#include "db/database.h"
#include "db/session_recorder.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "db/telemetry_chunk_codec.h"
#include "db/transaction.h"
#include "paper_session_samples.h"
#include "tests/support/postgres_server.h"

namespace {

using namespace exo;

// The paper's session, simulated once for every benchmark here.
const std::vector<TelemetrySample>& paperRun() {
    static const std::vector<TelemetrySample> samples = bench::simulatePaperSession();
    return samples;
}

struct BenchFile {
    std::filesystem::path dir;
    std::string path;
    BenchFile() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "exorehab-bench-XXXXXX").string();
        dir = ::mkdtemp(pattern.data());
        path = (dir / "bench.sqlite").string();
    }
    ~BenchFile() { std::filesystem::remove_all(dir); }
};

enum Engine : int { kSqlite = 0, kServer = 1 };

// A fresh database: a file, or a new database on the benchmark's own server (started once,
// on a unix socket, with the server's default durability: each commit flushed, as a clinic's
// server would). Empty with `why_not` set when the server's programs are missing.
std::string freshLocation(Engine engine, BenchFile& file, std::string& why_not) {
    if (engine == kSqlite) return file.path;
    ::setenv("EXOREHAB_PG_DURABLE", "1", 1);  // read when the server first starts
    exo::test::PostgresServer* server = exo::test::PostgresServer::shared(why_not);
    return server ? server->createDatabase() : std::string();
}

db::Subject benchSubject(const std::string& code) {
    db::Subject subject;
    subject.code = code;
    subject.sex = 'M';
    subject.birth_year = 1980;
    subject.body_mass_kg = 95.0;
    subject.height_m = 1.88;
    return subject;
}

// One recorded session: the database, its row and the recorder thread.
struct Recording {
    BenchFile file;
    std::optional<db::Database> database;
    std::optional<db::SessionRecorder> recorder;

    explicit Recording(const std::string& location) {
        database.emplace(location.empty() ? file.path : location);
        db::SessionStart start;
        start.subject_id = db::SubjectRepository(database->connection())
                               .add(benchSubject("BENCH"), PlantParams{}.limits);
        start.exercise_name = "paper";
        start.controller_kind = "nn-itsm";
        start.backend = "bench";
        const auto session = db::SessionRepository(database->connection()).begin(start);
        recorder.emplace(database->openAnotherConnection(), session);
        recorder->start();
    }
    // Hands over `count` samples (the paper run repeated, time running on) as fast as the
    // recorder takes them (waiting while it is behind: nothing is dropped), then stops it.
    db::RecorderStats record(std::uint64_t count) {
        const auto& run = paperRun();
        for (std::uint64_t k = 0; k < count; ++k) {
            TelemetrySample s = run[k % run.size()];
            s.cycle = k;
            s.t = static_cast<double>(k) * 1e-3;
            recorder->append(s);
        }
        return recorder->stop();
    }
};

// range(0): samples per iteration; range(1): the engine (0 an SQLite file, 1 a server).
void BM_RecorderThroughput(benchmark::State& state) {
    const auto count = static_cast<std::uint64_t>(state.range(0));
    const auto engine = static_cast<Engine>(state.range(1));
    paperRun();
    std::uint64_t total = 0;
    for (auto _ : state) {
        state.PauseTiming();  // creating the database and the session is not recording
        BenchFile scratch;
        std::string why_not;
        const std::string location = freshLocation(engine, scratch, why_not);
        if (location.empty()) {
            state.SkipWithError(why_not.c_str());
            break;
        }
        auto recording = std::make_unique<Recording>(engine == kSqlite ? "" : location);
        state.ResumeTiming();
        const auto stats = recording->record(count);
        state.PauseTiming();
        if (stats.samples_written != count) state.SkipWithError("not every sample was written");
        total += stats.samples_written;
        recording.reset();
        state.ResumeTiming();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(total));
    state.counters["x_1kHz"] =
        benchmark::Counter(static_cast<double>(total) / 1000.0, benchmark::Counter::kIsRate);
}
// 2 min of session per iteration, each chunk committed: on the file with a full fsync
// (synchronous=FULL), on the server with its own WAL flush at each commit.
BENCHMARK(BM_RecorderThroughput)
    ->Args({120000, kSqlite})
    ->Args({120000, kServer})
    ->ArgNames({"samples", "server"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The Subjects page's read: 1,000 subjects listed (db::SubjectRepository::list).
void BM_SubjectList1000(benchmark::State& state) {
    const auto engine = static_cast<Engine>(state.range(0));
    BenchFile file;
    std::string why_not;
    const std::string location = freshLocation(engine, file, why_not);
    if (location.empty()) {
        state.SkipWithError(why_not.c_str());
        return;
    }
    db::Database database(location);
    {
        db::Transaction tx(database.connection());
        db::SubjectRepository subjects(database.connection());
        for (int i = 0; i < 1000; ++i) {
            subjects.add(benchSubject(fmt::format("P-{:04d}", i)), PlantParams{}.limits);
        }
        tx.commit();
    }
    for (auto _ : state) {
        const auto rows = db::SubjectRepository(database.connection()).list(false);
        if (rows.size() != 1000) state.SkipWithError("not 1,000 subjects");
        benchmark::DoNotOptimize(rows.data());
    }
}
BENCHMARK(BM_SubjectList1000)
    ->Arg(kSqlite)
    ->Arg(kServer)
    ->ArgName("server")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_StoragePer10Minutes(benchmark::State& state) {
    constexpr std::uint64_t kSamples = 600000;  // 10 min at 1 kHz
    paperRun();
    for (auto _ : state) {
        Recording recording("");
        recording.record(kSamples);
        recording.database->connection().exec("PRAGMA wal_checkpoint(TRUNCATE)");
        const auto bytes = static_cast<double>(std::filesystem::file_size(recording.file.path));
        state.counters["file_bytes"] = bytes;
        state.counters["bytes_per_sample"] = bytes / static_cast<double>(kSamples);
        state.counters["raw_bytes_per_sample"] = 16.0 + 8.0 * 18 + 1 + 8.0 * 8 + 1 + 4;
    }
}
BENCHMARK(BM_StoragePer10Minutes)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The codec alone (byte shuffle + zlib level 1), to tell its share from SQLite's.
void BM_EncodeChunk(benchmark::State& state) {
    const std::span<const TelemetrySample> chunk(paperRun().data() + 20000, 1000);
    for (auto _ : state) benchmark::DoNotOptimize(db::encodeTelemetryChunk(chunk));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 1000);
}
BENCHMARK(BM_EncodeChunk)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
