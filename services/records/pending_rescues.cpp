#include "services/records/pending_rescues.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "db/database_location.h"
#include "db/db_error.h"
#include "db/rescue_file.h"
#include "db/statement.h"
#include "services/records/session_records.h"

namespace exo::records {
namespace {

namespace fs = std::filesystem;

// Whether the file is a finished rescue of a session on `uri` (a file that cannot be read as
// one is not: `db import-rescue` says why when asked for it).
bool finishedRescueOf(const fs::path& file, const std::string& uri) {
    try {
        db::Connection c = db::openRescueFile(file.string());
        db::Statement st =
            c.prepare("SELECT r.database_path, s.status FROM rescue r, rescue_session s LIMIT 1");
        return st.step() && st.getText(0) == uri && st.getOptionalText(1).has_value();
    } catch (const std::exception&) {
        return false;
    }
}

// The file held against the station's other importers while it is imported (flock: apart
// from SQLite's own fcntl locks); released when this goes.
class HeldFile {
  public:
    explicit HeldFile(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
        if (fd_ >= 0 && ::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
            ::close(fd_);
            fd_ = -1;
        }
    }
    ~HeldFile() {
        if (fd_ >= 0) ::close(fd_);
    }
    HeldFile(const HeldFile&) = delete;
    HeldFile& operator=(const HeldFile&) = delete;
    bool held() const { return fd_ >= 0; }

  private:
    int fd_;
};

// Into rescue/imported/ (0700: health data), with its WAL and shared-memory files: a
// connection that read it may have left them, and the WAL may hold what the file does not.
std::string movedAside(const fs::path& file) {
    const fs::path done = file.parent_path() / "imported";
    fs::create_directories(done);
    fs::permissions(done, fs::perms::owner_all);
    const fs::path to = done / file.filename();
    for (const char* suffix : {"-wal", "-shm"}) {
        const fs::path side = file.string() + suffix;
        std::error_code ec;
        if (fs::exists(side, ec)) fs::rename(side, to.string() + suffix);
    }
    fs::rename(file, to);
    return to.string();
}

}  // namespace

std::vector<std::string> pendingRescues(const std::string& database_uri) {
    if (!db::isServerUri(database_uri)) return {};
    std::vector<std::pair<fs::file_time_type, std::string>> found;
    std::error_code ec;
    const fs::path folder = db::serverRescueFolder();
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
        const std::string name = e.path().filename().string();
        if (!e.is_regular_file(ec) || name.find(".rescue-") == std::string::npos ||
            e.path().extension() != ".sqlite" || !finishedRescueOf(e.path(), database_uri)) {
            continue;
        }
        found.emplace_back(e.last_write_time(ec), e.path().string());
    }
    std::sort(found.begin(), found.end());
    std::vector<std::string> out;
    for (auto& [when, path] : found) out.push_back(std::move(path));
    return out;
}

std::vector<PendingImport> importPendingRescues(db::Connection& server, const db::AuditUser& who,
                                                const std::array<JointLimits, kJoints>& limits) {
    std::vector<PendingImport> out;
    for (const std::string& path : pendingRescues(server.path())) {
        const HeldFile held(path);
        // Another importer has it, or has just imported and moved it.
        if (!held.held() || !fs::exists(path)) continue;
        PendingImport p;
        p.path = path;
        try {
            p.imported = importRescueAs(server, who, path, limits);
        } catch (const std::exception& e) {
            p.error = e.what();
            out.push_back(std::move(p));
            continue;
        }
        try {
            p.moved_to = movedAside(path);
        } catch (const std::exception& e) {
            // Imported, but it stays: a second import would make a second session.
            p.error = std::string("imported, but not moved to rescue/imported/: ") + e.what();
        }
        out.push_back(std::move(p));
    }
    return out;
}

}  // namespace exo::records
