// services::exportSessionCsv: the CSV (a "# " line of units, the header, one row a sample)
// reads back to the recorded samples; exportSessionJson: the session's summary. An unknown
// session or an unwritable path is a clear error that leaves no file.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/io/measurement_csv.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "db/telemetry_log.h"
#include "service_test_support.h"
#include "services/session/session_export.h"

namespace exo {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitLine(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    return cells;
}

std::vector<std::string> readLines(const fs::path& path) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

class SessionExport : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("exorehab-export-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        database_ = std::make_unique<db::Database>((dir_ / "s.sqlite").string());
        db::Subject subject;
        subject.code = "P-0001";
        subject.birth_year = 1970;
        subject.body_mass_kg = 72.0;
        subject.height_m = 1.69;
        db::SubjectRepository(database_->connection()).add(subject, PlantParams{}.limits);
        services::RunRequest base;
        base.duration = 2.0;
        const services::StoredRun stored =
            services::resolveStoredRun(*database_, "P-0001", "paper", base);
        auto controller = makeController(stored.run.config, stored.run.plant);
        services::SessionOptions options;
        options.command = "test";
        services::SessionControl control;
        const auto r = services::runRecordedSession(
            *database_, stored, db::WeightsChoice::scratch(), *controller, options, control);
        ASSERT_EQ(r.recorded.status, db::SessionStatus::Completed) << r.recorded.end_reason;
        session_id_ = r.recorded.session_id;
    }
    void TearDown() override {
        database_.reset();
        fs::remove_all(dir_);
    }

    fs::path dir_;
    std::unique_ptr<db::Database> database_;
    std::int64_t session_id_ = 0;
};

// verifies: RC-41
TEST_F(SessionExport, CsvReadsBackToTheRecordedSamples) {
    const fs::path csv = dir_ / "session.csv";
    const std::int64_t rows = services::exportSessionCsv(*database_, session_id_, csv.string());
    const auto samples = db::TelemetryLogReader(database_->connection()).readAll(session_id_);
    ASSERT_GT(samples.size(), 2000u);
    EXPECT_EQ(rows, static_cast<std::int64_t>(samples.size()));

    const auto lines = readLines(csv);
    ASSERT_EQ(lines.size(), samples.size() + 2);  // units, header, then one row a sample
    ASSERT_EQ(lines[0].rfind("# ", 0), 0u) << lines[0];
    const auto units = splitLine(lines[0].substr(2));
    const auto header = splitLine(lines[1]);
    // Each column named again with its unit, in the header's order.
    ASSERT_EQ(units.size(), header.size());
    for (std::size_t i = 0; i < header.size(); ++i) {
        EXPECT_EQ(units[i].rfind(header[i] + " [", 0), 0u) << units[i];
        EXPECT_EQ(units[i].back(), ']') << units[i];
    }
    EXPECT_EQ(units[0], "t [s]");
    EXPECT_EQ(units[1], "q_1 [rad]");
    EXPECT_EQ(units[3], "dq_1 [rad/s]");
    EXPECT_EQ(units[7], "u_1 [N m]");
    EXPECT_EQ(units[13], "s_norm [rad/s]");
    ASSERT_GE(header.size(), 16u);
    EXPECT_EQ(header[0], "t");
    EXPECT_EQ(header[1], "q_1");
    EXPECT_EQ(header[5], "q_des_1");
    EXPECT_EQ(header[7], "u_1");
    EXPECT_EQ(header[15], "theta_1");  // the NN-ITSM controller's parameter label
    for (std::size_t i : {std::size_t{0}, samples.size() / 2, samples.size() - 1}) {
        const auto cells = splitLine(lines[i + 2]);
        ASSERT_EQ(cells.size(), header.size()) << "row " << i;
        // Shortest round-trip text: the doubles read back exactly.
        EXPECT_EQ(std::stod(cells[0]), samples[i].t) << "row " << i;
        EXPECT_EQ(std::stod(cells[1]), samples[i].q[0]) << "row " << i;
        EXPECT_EQ(std::stod(cells[6]), samples[i].q_des[1]) << "row " << i;
        EXPECT_EQ(std::stod(cells[8]), samples[i].u[1]) << "row " << i;
        EXPECT_EQ(std::stod(cells[13]), samples[i].s_norm) << "row " << i;
    }
    // Nothing but the CSV and the database is left in the folder.
    for (const auto& entry : fs::directory_iterator(dir_)) {
        const std::string name = entry.path().filename().string();
        EXPECT_TRUE(name == "session.csv" || name.rfind("s.sqlite", 0) == 0) << name;
    }
}

TEST_F(SessionExport, UnknownSessionIsAnErrorAndWritesNothing) {
    const fs::path csv = dir_ / "none.csv";
    try {
        services::exportSessionCsv(*database_, session_id_ + 41, csv.string());
        FAIL() << "an unknown session was exported";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("no session with id"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(csv));
}

// verifies: RC-41
TEST_F(SessionExport, UnwritablePathIsAnErrorAndLeavesNoFile) {
    const fs::path csv = dir_ / "missing-folder" / "session.csv";
    try {
        services::exportSessionCsv(*database_, session_id_, csv.string());
        FAIL() << "wrote into a folder that does not exist";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(csv.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(csv.parent_path()));
    EXPECT_THROW(services::exportSessionCsv(*database_, session_id_, dir_.string()),
                 std::runtime_error);
}

// verifies: RC-41
TEST_F(SessionExport, AnExistingFileIsReplacedWhole) {
    const fs::path csv = dir_ / "session.csv";
    std::ofstream(csv) << "old content that is longer than nothing\n";
    const std::int64_t rows = services::exportSessionCsv(*database_, session_id_, csv.string());
    EXPECT_EQ(readLines(csv).size(), static_cast<std::size_t>(rows) + 2);
    EXPECT_EQ(splitLine(readLines(csv)[1])[0], "t");
}

TEST_F(SessionExport, ReplayReadsTheExportedCsv) {
    const fs::path csv = dir_ / "session.csv";
    const std::int64_t rows = services::exportSessionCsv(*database_, session_id_, csv.string());
    // The units line is a comment to the reader `replay` uses.
    const auto measured = readMeasurementCsv(csv.string(), 0.001);
    const auto samples = db::TelemetryLogReader(database_->connection()).readAll(session_id_);
    ASSERT_EQ(static_cast<std::int64_t>(measured.size()), rows);
    EXPECT_EQ(measured.back().q[1], samples.back().q[1]);
}

TEST_F(SessionExport, JsonSummaryHoldsMetadataMetricsAndEvents) {
    const fs::path file = dir_ / "session.json";
    services::exportSessionJson(*database_, session_id_, file.string());
    std::ifstream in(file);
    const auto j = nlohmann::json::parse(in);
    const auto record = db::SessionRepository(database_->connection()).get(session_id_);
    EXPECT_EQ(j["id"], session_id_);
    EXPECT_EQ(j["subject"], "P-0001");
    EXPECT_EQ(j["status"], "completed");
    EXPECT_EQ(j["controller"], "nn-itsm");
    EXPECT_EQ(j["started_at"], record.started_at);
    EXPECT_TRUE(j["initial_weights"].is_null());
    // The metrics as stored (summaryToJson's keys), not computed again.
    EXPECT_EQ(j["metrics"], nlohmann::json::parse(*record.metrics_json));
    EXPECT_TRUE(j["timing"].contains("period_us"));
    const auto events = db::TelemetryLogReader(database_->connection()).events(session_id_);
    ASSERT_EQ(j["events"].size(), events.size());
    for (std::size_t i = 0; i < events.size(); ++i) {
        EXPECT_EQ(j["events"][i]["t"], events[i].t);
        EXPECT_EQ(j["events"][i]["code"], events[i].code_name);
        EXPECT_EQ(j["events"][i]["message"], events[i].message);
    }
    EXPECT_EQ(j["log"]["samples"],
              db::TelemetryLogReader(database_->connection()).totals(session_id_).samples);
    // Unknown session, unwritable path: an error and no file.
    EXPECT_THROW(
        services::exportSessionJson(*database_, session_id_ + 9, (dir_ / "x.json").string()),
        std::invalid_argument);
    EXPECT_FALSE(fs::exists(dir_ / "x.json"));
    const fs::path missing = dir_ / "missing-folder" / "s.json";
    EXPECT_THROW(services::exportSessionJson(*database_, session_id_, missing.string()),
                 std::runtime_error);
    EXPECT_FALSE(fs::exists(missing.parent_path()));
}

}  // namespace
}  // namespace exo
