// The PDF reports (ui/report): how long a 10-minute session's report takes, from the file
// (load: one pass over the 600,000-sample log, decimation, metrics) to the written PDF
// (render: layout, 8 vector plots, tables, events). The session is recorded once, free-
// running on the simulator (a few seconds), into a temporary database. The argument is the
// log's chunk layout: 3 as recorded, 2 the same session rewritten as the layout before it.
// The CSV export (`session export --csv`) of the same session, both layouts. The second
// argument, where there is one: 1 for the same session recorded on a PostgreSQL server of the
// benchmark's own (a clinic server, issue 28; durable, on a unix socket), 0 for the file.
//   build/tests/bench/exorehab_report_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

#include <QGuiApplication>

#include "core/config/controller_factory.h"
#include "db/database.h"
#include "db/statement.h"
#include "db/subject_repository.h"
#include "db/telemetry_chunk_codec.h"
#include "db/transaction.h"
#include "services/session/session_export.h"
#include "services/session/session_service.h"
#include "tests/support/postgres_server.h"
#include "ui/report/progress_report.h"
#include "ui/report/session_report.h"

namespace {

using namespace exo;

struct TenMinuteSession {
    std::filesystem::path dir;
    std::unique_ptr<db::Database> database;
    std::int64_t id = 0;

    TenMinuteSession(std::uint16_t layout, bool on_server) {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "exorehab-report-bench-XXXXXX").string();
        dir = ::mkdtemp(pattern.data());
        std::string location = (dir / "bench.sqlite").string();
        if (on_server) {
            ::setenv("EXOREHAB_PG_DURABLE", "1", 1);
            std::string why_not;
            exo::test::PostgresServer* server = exo::test::PostgresServer::shared(why_not);
            if (!server) throw std::runtime_error(why_not);
            location = server->createDatabase();
        }
        database = std::make_unique<db::Database>(location);
        db::Subject s;
        s.code = "P-BENCH";
        s.birth_year = 1960;
        s.body_mass_kg = 72.0;
        s.height_m = 1.70;
        db::SubjectRepository(database->connection()).add(s, PlantParams{}.limits);
        services::RunRequest base;
        base.duration = 600.0;
        const auto stored = services::resolveStoredRun(*database, "P-BENCH", "paper", base);
        auto controller = makeController(stored.run.config, stored.run.plant);
        services::SessionOptions options;
        options.command = "bench";
        services::SessionControl control;
        id = services::runRecordedSession(*database, stored, db::WeightsChoice::scratch(),
                                          *controller, options, control)
                 .recorded.session_id;
        if (layout != db::kTelemetryLayoutVersion) rewriteIn(layout);
    }
    // Rewrites the log in an older layout (as a file recorded before layout 3 holds it).
    void rewriteIn(std::uint16_t layout) {
        db::Connection& c = database->connection();
        db::Transaction tx(c);
        db::Statement select = c.prepare("SELECT id, data FROM telemetry_chunk");
        db::Statement update =
            c.prepare("UPDATE telemetry_chunk SET data = ?, layout_version = ? WHERE id = ?");
        while (select.step()) {
            const auto blob =
                db::encodeTelemetryChunk(db::decodeTelemetryChunk(select.getBlob(1)), layout);
            update.reset();
            update.bind(1, std::span<const std::uint8_t>(blob)).bind(2, static_cast<int>(layout));
            update.bind(3, select.getInt(0)).run();
        }
        tx.commit();
    }
    ~TenMinuteSession() {
        database.reset();
        std::filesystem::remove_all(dir);
    }
    QString pdf() const { return QString::fromStdString((dir / "report.pdf").string()); }
};

TenMinuteSession& session(std::int64_t layout, std::int64_t on_server = 0) {
    static TenMinuteSession v3(3, false);
    static TenMinuteSession v2(2, false);
    if (on_server != 0) {
        static TenMinuteSession server(3, true);
        return server;
    }
    return layout == 2 ? v2 : v3;
}

// The session of the benchmark's arguments; none (the benchmark skipped, saying why) when
// the server's programs are missing.
TenMinuteSession* sessionOf(benchmark::State& state) {
    try {
        return &session(state.range(0), state.range(1));
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return nullptr;
    }
}

// Load and render, as `exorehab-cli report --session N` and the History page do.
void BM_SessionReport_10min(benchmark::State& state) {
    TenMinuteSession* on = sessionOf(state);
    if (on == nullptr) return;
    auto& s = *on;
    for (auto _ : state) {
        const auto data = report::loadSessionReportData(*s.database, s.id);
        benchmark::DoNotOptimize(ui::writeSessionReport(data, s.pdf()).pages);
    }
    state.counters["samples"] =
        static_cast<double>(report::loadSessionReportData(*s.database, s.id).log.figures.samples);
    state.counters["pdf_kB"] =
        static_cast<double>(std::filesystem::file_size(s.dir / "report.pdf")) / 1000.0;
}
BENCHMARK(BM_SessionReport_10min)
    ->Args({3, 0})
    ->Args({2, 0})
    ->Args({3, 1})
    ->ArgNames({"layout", "server"})
    ->Unit(benchmark::kMillisecond);

// The parts: reading and reducing the log, then the PDF alone.
void BM_SessionReportLoad_10min(benchmark::State& state) {
    auto& s = session(state.range(0));
    for (auto _ : state) {
        benchmark::DoNotOptimize(
            report::loadSessionReportData(*s.database, s.id).log.figures.samples);
    }
}
BENCHMARK(BM_SessionReportLoad_10min)->Arg(3)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_SessionReportRender_10min(benchmark::State& state) {
    auto& s = session(state.range(0));
    const auto data = report::loadSessionReportData(*s.database, s.id);
    for (auto _ : state) benchmark::DoNotOptimize(ui::writeSessionReport(data, s.pdf()).pages);
}
BENCHMARK(BM_SessionReportRender_10min)->Arg(3)->Unit(benchmark::kMillisecond);

// `session export --csv` of the same session: reading the log and writing 600,000 rows.
void BM_SessionExportCsv_10min(benchmark::State& state) {
    TenMinuteSession* on = sessionOf(state);
    if (on == nullptr) return;
    auto& s = *on;
    const std::string csv = (s.dir / "export.csv").string();
    for (auto _ : state) {
        benchmark::DoNotOptimize(services::exportSessionCsv(*s.database, s.id, csv));
    }
}
BENCHMARK(BM_SessionExportCsv_10min)
    ->Args({3, 0})
    ->Args({2, 0})
    ->Args({3, 1})
    ->ArgNames({"layout", "server"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
