#include "services/session/session_export.h"

#include <filesystem>
#include <span>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "core/config/controller_factory.h"
#include "core/io/telemetry_csv.h"
#include "db/db_error.h"
#include "db/session_repository.h"
#include "db/telemetry_log.h"
#include "db/weights_repository.h"
#include "services/session/session_json.h"

namespace exo::services {
namespace {

// Removes the temporary file unless the export completed.
class TemporaryFile {
  public:
    explicit TemporaryFile(std::filesystem::path path) : path_(std::move(path)) {}
    ~TemporaryFile() {
        std::error_code ignored;
        if (!released_) std::filesystem::remove(path_, ignored);
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    const std::filesystem::path& path() const { return path_; }
    void release() { released_ = true; }

  private:
    std::filesystem::path path_;
    bool released_ = false;
};

std::runtime_error unwritable(const std::string& path, const std::string& why) {
    return std::runtime_error("cannot write the CSV file '" + path + "': " + why +
                              " (choose a file in a folder you can write to)");
}

}  // namespace

std::string csvUnit(const std::string& column) {
    const auto starts = [&](const char* prefix) { return column.rfind(prefix, 0) == 0; };
    if (column == "t" || column == "tau") return "s";
    if (starts("dq_")) return "rad/s";  // dq_1, dq_des_1
    if (starts("q_") || starts("e_")) return "rad";
    if (starts("u_")) return "N m";  // u, u_nn, u_sm, u_cmd, u_meas
    if (column == "s_norm") return "rad/s";
    if (column == "w_norm" || starts("theta_")) return "1";
    return "SI";  // the seed-001 parameter estimates: masses, inertias, lengths
}

std::string csvUnitsLine(const std::vector<std::string>& columns) {
    std::string line = "# ";
    for (std::size_t i = 0; i < columns.size(); ++i) {
        if (i > 0) line += ',';
        line += columns[i] + " [" + csvUnit(columns[i]) + "]";
    }
    return line;
}

namespace {

std::int64_t writeRows(db::Database& database, const db::SessionRecord& session,
                       const std::string& file) {
    // The parameter columns are named and counted as the session's controller does.
    RunConfig config;
    config.controller_kind = session.controller_kind;
    const auto controller = makeController(config);
    const auto count = static_cast<int>(controller->parameters().size());
    const auto columns = TelemetryCsvWriter::columnNames(controller->parameterLabel(), count);
    TelemetryCsvWriter csv(file, controller->parameterLabel(), count, csvUnitsLine(columns));
    std::int64_t rows = 0;
    db::TelemetryLogReader(database.connection())
        .forEachChunk(session.id, [&](std::span<const TelemetrySample> samples) {
            for (const auto& s : samples) csv.writeSample(s);
            rows += static_cast<std::int64_t>(samples.size());
        });
    csv.close();
    return rows;
}

db::SessionRecord findSession(db::Database& database, std::int64_t session_id) {
    auto session = db::SessionRepository(database.connection()).find(session_id);
    if (!session) {
        throw std::invalid_argument("no session with id " + std::to_string(session_id) +
                                    " (see `exorehab-cli session list`)");
    }
    return std::move(*session);
}

}  // namespace

std::int64_t exportSessionCsv(db::Database& database, std::int64_t session_id,
                              const std::string& path) {
    const std::optional<db::SessionRecord> session = findSession(database, session_id);
    if (path.empty()) throw std::invalid_argument("no CSV file name given");
    const std::filesystem::path target(path);
    if (std::filesystem::is_directory(target)) {
        throw unwritable(path, "it is a folder, not a file");
    }
    // Next to the target, so the rename stays on one file system.
    TemporaryFile partial(target.string() + ".part-" + std::to_string(::getpid()));
    std::int64_t rows = 0;
    try {
        rows = writeRows(database, *session, partial.path().string());
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const db::DbError*>(&e) != nullptr) throw;
        throw unwritable(path, e.what());
    }
    std::error_code ec;
    std::filesystem::rename(partial.path(), target, ec);
    if (ec) throw unwritable(path, ec.message());
    partial.release();
    return rows;
}

namespace {

nlohmann::json textOrNull(const std::optional<std::string>& s) {
    return s ? nlohmann::json(*s) : nlohmann::json();
}

nlohmann::json objectOrNull(const std::optional<std::string>& s) {
    if (!s) return nullptr;
    auto j = nlohmann::json::parse(*s, nullptr, false);
    return j.is_discarded() ? nlohmann::json(*s) : j;
}

// A stored event as the runtime published it, so eventToJson writes it the one way.
SessionEvent toSessionEvent(const db::StoredEvent& e) {
    SessionEvent out;
    out.t = e.t;
    out.code = static_cast<EventCode>(e.code);
    out.joint = e.joint.value_or(-1);
    out.values = {e.value1, e.value2};
    e.message.copy(out.message.data(), out.message.size() - 1);
    return out;
}

}  // namespace

nlohmann::json storedEventsJson(const db::TelemetryLogReader& log, std::int64_t session_id) {
    nlohmann::json events = nlohmann::json::array();
    for (const auto& e : log.events(session_id)) {
        nlohmann::json j = eventToJson(toSessionEvent(e), e.time ? &*e.time : nullptr);
        j["code"] = e.code_name;  // as stored, also for a code this build does not know
        events.push_back(std::move(j));
    }
    return events;
}

nlohmann::json sessionSummaryJson(db::Database& database, std::int64_t session_id) {
    const db::SessionRecord r = findSession(database, session_id);
    db::Connection& c = database.connection();
    const db::TelemetryLogReader log(c);
    const auto totals = log.totals(r.id);
    nlohmann::json weights;
    if (r.initial_weights_id) {
        weights = {{"id", *r.initial_weights_id}};
        for (const auto& w : db::WeightsRepository(c).list(r.subject_id)) {
            if (w.id != *r.initial_weights_id) continue;
            weights["version"] = w.version;
            weights["learned_in_session"] = w.session_id ? nlohmann::json(*w.session_id) : nullptr;
        }
    }
    const nlohmann::json events = storedEventsJson(log, r.id);
    return {
        {"id", r.id},
        {"subject", r.subject_code},
        {"exercise", r.exercise_name},
        {"controller", r.controller_kind},
        {"backend", r.backend},
        {"realtime", r.realtime},
        {"status", db::toString(r.status)},
        {"started_at", r.started_at},
        {"ended_at", textOrNull(r.ended_at)},
        {"end_reason", textOrNull(r.end_reason)},
        {"note", r.note},
        {"therapist", {{"user_name", r.user_name}, {"display_name", r.user_display_name}}},
        {"initial_weights", weights},
        {"log",
         {{"samples", totals.samples},
          {"chunks", totals.chunks},
          {"t_last", totals.t_last},
          {"first_cycle", totals.first_cycle},
          {"last_cycle", totals.last_cycle}}},
        {"metrics", objectOrNull(r.metrics_json)},
        {"timing", objectOrNull(r.timing_json)},
        {"events", events},
        {"exercise_delivered_s",
         r.exercise ? nlohmann::json(r.exercise->delivered) : nlohmann::json()},
        {"exercise_planned_s", r.exercise ? nlohmann::json(r.exercise->planned) : nlohmann::json()},
        {"exercise_snapshot", r.exercise_snapshot},
        {"config_snapshot", r.config_snapshot}};
}

void exportSessionJson(db::Database& database, std::int64_t session_id, const std::string& path) {
    if (path.empty()) throw std::invalid_argument("no JSON file name given");
    const nlohmann::json summary = sessionSummaryJson(database, session_id);
    if (std::filesystem::is_directory(path)) {
        throw std::runtime_error("cannot write the JSON file '" + path +
                                 "': it is a folder, not a file");
    }
    try {
        writeJsonFile(path, summary);
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string(e.what()) +
                                 " (choose a file in a folder you can write to)");
    }
}

}  // namespace exo::services
