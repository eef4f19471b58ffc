#include "db/rescue_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>

#include <fmt/format.h>

#include "core/io/app_paths.h"
#include "db/database_location.h"
#include "db/db_error.h"
#include "db/end_cause_columns.h"
#include "db/statement.h"
#include "db/telemetry_chunk_codec.h"
#include "db/transaction.h"

namespace exo::db {
namespace {

constexpr const char* kRescueSchema = R"sql(
CREATE TABLE rescue (
  format_version INTEGER NOT NULL, database_path TEXT NOT NULL, session_id INTEGER NOT NULL,
  reason TEXT NOT NULL,
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')));
CREATE TABLE rescue_subject (
  code TEXT NOT NULL, sex TEXT NOT NULL, birth_year INTEGER NOT NULL, body_mass_kg REAL NOT NULL,
  height_m REAL NOT NULL, dominant_side TEXT, rom_shoulder_min REAL, rom_shoulder_max REAL,
  rom_elbow_min REAL, rom_elbow_max REAL, notes TEXT NOT NULL);
CREATE TABLE rescue_session (
  exercise_name TEXT NOT NULL, exercise_snapshot TEXT NOT NULL, controller_kind TEXT NOT NULL,
  config_snapshot TEXT NOT NULL, backend TEXT NOT NULL, realtime INTEGER NOT NULL,
  status TEXT, end_reason TEXT, timing_json TEXT, metrics_json TEXT,
  user_name TEXT,  -- who ran it; absent from files written before accounts
  -- Absent from files written before these: the session's kind, and how it ended as data
  -- (the session table's end_* columns), so that the import keeps both.
  kind TEXT, end_code INTEGER, end_event INTEGER, end_t REAL, end_joint INTEGER,
  end_value1 REAL, end_value2 REAL);
CREATE TABLE rescue_chunk (
  seq INTEGER PRIMARY KEY, first_cycle INTEGER NOT NULL, sample_count INTEGER NOT NULL,
  t_first REAL NOT NULL, t_last REAL NOT NULL, layout_version INTEGER NOT NULL,
  data BLOB NOT NULL);
CREATE TABLE rescue_event (
  id INTEGER PRIMARY KEY, t REAL NOT NULL, code INTEGER NOT NULL, code_name TEXT NOT NULL,
  joint INTEGER, value1 REAL NOT NULL, value2 REAL NOT NULL, message TEXT NOT NULL);
CREATE TABLE rescue_weights (controller_kind TEXT NOT NULL, blob BLOB NOT NULL);
)sql";

Connection createPrivate(const std::string& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, S_IRUSR | S_IWUSR);
    if (fd < 0) {
        throw DbError(
            fmt::format("cannot create the rescue file '{}': {}", path, std::strerror(errno)));
    }
    ::close(fd);
    Connection c(path, Connection::Mode::ReadWrite);
    c.configureForWriting();
    return c;
}

void insertChunkRow(Statement& st, std::int64_t seq, std::int64_t first_cycle,
                    std::int64_t sample_count, double t_first, double t_last, int layout,
                    std::span<const std::uint8_t> data) {
    st.reset();
    st.bind(1, seq).bind(2, first_cycle).bind(3, sample_count).bind(4, t_first).bind(5, t_last);
    st.bind(6, layout).bind(7, data).run();
}

constexpr const char* kInsertChunk =
    "INSERT INTO rescue_chunk (seq, first_cycle, sample_count, t_first, t_last, layout_version, "
    "data) VALUES (?, ?, ?, ?, ?, ?, ?)";
constexpr const char* kInsertEvent =
    "INSERT INTO rescue_event (t, code, code_name, joint, value1, value2, message) "
    "VALUES (?, ?, ?, ?, ?, ?, ?)";

}  // namespace

std::string serverRescueFolder() {
    const std::string dir = appDataDir() + "/rescue";
    std::filesystem::create_directories(dir);
    std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
    return dir;
}

std::string rescuePathFor(const std::string& database_path, std::int64_t session_id) {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
    if (!isServerUri(database_path)) {
        return fmt::format("{}.rescue-{}-{}.sqlite", database_path, session_id, stamp);
    }
    // A server's session has no file to sit beside: the station's data folder keeps it, named
    // after the server's URI (which carries no password), until `db import-rescue` takes it.
    std::string base = fileNamePart(database_path.substr(database_path.find("://") + 3));
    if (base.size() > 120) base.resize(120);
    std::string dir;
    try {
        dir = serverRescueFolder();
    } catch (const std::exception&) {
        dir = std::filesystem::temp_directory_path().string();  // named in the failure if so
    }
    return fmt::format("{}/{}.rescue-{}-{}.sqlite", dir, base, session_id, stamp);
}

RescueFile::RescueFile(const std::string& path, const RescueHeader& h, std::string_view reason)
    : c_(createPrivate(path)) {
    Transaction tx(c_);
    c_.exec(kRescueSchema);
    c_.exec(fmt::format("PRAGMA application_id = {}", kRescueApplicationId));
    c_.prepare(
          "INSERT INTO rescue (format_version, database_path, session_id, reason) VALUES "
          "(?, ?, ?, ?)")
        .bind(1, kRescueFormatVersion)
        .bind(2, h.database_path)
        .bind(3, h.session_id)
        .bind(4, reason)
        .run();
    const Subject& s = h.subject;
    Statement sub = c_.prepare(
        "INSERT INTO rescue_subject (code, sex, birth_year, body_mass_kg, height_m, "
        "dominant_side, rom_shoulder_min, rom_shoulder_max, rom_elbow_min, rom_elbow_max, notes) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    sub.bind(1, s.code).bind(2, std::string(1, s.sex)).bind(3, s.birth_year);
    sub.bind(4, s.body_mass_kg).bind(5, s.height_m).bind(6, s.dominant_side);
    for (int j = 0; j < kJoints; ++j) {
        const auto& r = s.rom[static_cast<std::size_t>(j)];
        sub.bind(7 + 2 * j, r ? std::optional<double>(r->min) : std::nullopt);
        sub.bind(8 + 2 * j, r ? std::optional<double>(r->max) : std::nullopt);
    }
    sub.bind(11, s.notes).run();
    const SessionStart& st = h.start;
    c_.prepare(
          "INSERT INTO rescue_session (exercise_name, exercise_snapshot, controller_kind, "
          "config_snapshot, backend, realtime, user_name, kind) VALUES (?, ?, ?, ?, ?, ?, ?, ?)")
        .bind(1, st.exercise_name)
        .bind(2, st.exercise_snapshot)
        .bind(3, st.controller_kind)
        .bind(4, st.config_snapshot)
        .bind(5, st.backend)
        .bind(6, st.realtime ? 1 : 0)
        .bind(7, h.user_name)
        .bind(8, toString(st.kind))
        .run();
    tx.commit();
}

void RescueFile::copyCommitted(Connection& from, std::int64_t session_id) {
    Transaction tx(c_);
    Statement read = from.prepare(
        "SELECT first_cycle, sample_count, t_first, t_last, layout_version, data FROM "
        "telemetry_chunk WHERE session_id = ? ORDER BY seq");
    read.bind(1, session_id);
    Statement insert = c_.prepare(kInsertChunk);
    while (read.step()) {
        const std::vector<std::uint8_t> data = read.getBlob(5);
        insertChunkRow(insert, next_seq_++, read.getInt(0), read.getInt(1), read.getDouble(2),
                       read.getDouble(3), static_cast<int>(read.getInt(4)), data);
        ++chunks_;
        samples_ += read.getInt(1);
    }
    Statement events = from.prepare(
        "SELECT t, code, code_name, joint, value1, value2, message FROM session_event WHERE "
        "session_id = ? ORDER BY id");
    events.bind(1, session_id);
    Statement put = c_.prepare(kInsertEvent);
    while (events.step()) {
        put.reset();
        put.bind(1, events.getDouble(0)).bind(2, events.getInt(1)).bind(3, events.getText(2));
        put.bind(4, events.getOptionalInt(3)).bind(5, events.getDouble(4));
        put.bind(6, events.getDouble(5)).bind(7, events.getText(6)).run();
    }
    tx.commit();
}

void RescueFile::append(std::span<const TelemetrySample> samples,
                        std::span<const SessionEvent> events) {
    if (samples.empty() && events.empty()) return;
    Transaction tx(c_);
    if (!samples.empty()) {
        Statement insert = c_.prepare(kInsertChunk);
        const std::vector<std::uint8_t> blob = encodeTelemetryChunk(samples);
        insertChunkRow(insert, next_seq_, static_cast<std::int64_t>(samples.front().cycle),
                       static_cast<std::int64_t>(samples.size()), samples.front().t,
                       samples.back().t, kTelemetryLayoutVersion, blob);
    }
    Statement put = c_.prepare(kInsertEvent);
    for (const SessionEvent& e : events) {
        const std::size_t length = strnlen(e.message.data(), e.message.size());
        put.reset();
        put.bind(1, e.t).bind(2, static_cast<int>(e.code)).bind(3, toString(e.code));
        put.bind(4, e.joint >= 0 ? std::optional<std::int64_t>(e.joint) : std::nullopt);
        put.bind(5, e.values[0]).bind(6, e.values[1]);
        put.bind(7, std::string_view(e.message.data(), length)).run();
    }
    tx.commit();
    if (!samples.empty()) {
        ++next_seq_;
        ++chunks_;
        samples_ += static_cast<std::int64_t>(samples.size());
    }
}

void RescueFile::finish(const SessionEnd& end) {
    Statement st = c_.prepare(
        "UPDATE rescue_session SET status = ?, end_reason = ?, timing_json = ?, "
        "metrics_json = ?, end_code = ?, end_event = ?, end_t = ?, end_joint = ?, "
        "end_value1 = ?, end_value2 = ?");
    st.bind(1, toString(end.status))
        .bind(2, end.end_reason)
        .bind(3, end.timing_json)
        .bind(4, end.metrics_json);
    bindEndCause(st, 5, end.end_cause);
    st.run();
}

void RescueFile::saveWeights(std::string_view controller_kind,
                             const std::vector<std::uint8_t>& blob) {
    c_.prepare("INSERT INTO rescue_weights (controller_kind, blob) VALUES (?, ?)")
        .bind(1, controller_kind)
        .bind(2, std::span<const std::uint8_t>(blob))
        .run();
}

}  // namespace exo::db
