#include "app/services/session_export.h"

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

std::int64_t writeRows(db::Database& database, const db::SessionRecord& session,
                       const std::string& file) {
    // The parameter columns are named and counted as the session's controller does.
    RunConfig config;
    config.controller_kind = session.controller_kind;
    const auto controller = makeController(config);
    TelemetryCsvWriter csv(file, controller->parameterLabel(),
                           static_cast<int>(controller->parameters().size()));
    std::int64_t rows = 0;
    db::TelemetryLogReader(database.connection())
        .forEachChunk(session.id, [&](std::span<const TelemetrySample> samples) {
            for (const auto& s : samples) csv.writeSample(s);
            rows += static_cast<std::int64_t>(samples.size());
        });
    csv.close();
    return rows;
}

}  // namespace

std::int64_t exportSessionCsv(db::Database& database, std::int64_t session_id,
                              const std::string& path) {
    const auto session = db::SessionRepository(database.connection()).find(session_id);
    if (!session) {
        throw std::invalid_argument("no session with id " + std::to_string(session_id) +
                                    " (see `exorehab-cli session list`)");
    }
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

}  // namespace exo::services
