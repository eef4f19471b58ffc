#pragma once
// Opening the ExoRehab file: refuse what is not ours or is newer, migrate what is
// older, then mark sessions a crash left `running` as `interrupted`.
#include <string>

#include "db/connection.h"

namespace exo::db {

// ($XDG_DATA_HOME or ~/.local/share)/exorehab/exorehab.sqlite, its folder created 0700.
// Throws DbError when neither XDG_DATA_HOME nor HOME is set or the folder cannot be made.
std::string defaultDatabasePath();

struct OpenReport {
    int version_before = 0;  // 0: a new file
    int version_after = 0;
    int sessions_interrupted = 0;  // left `running` by a crash, now `interrupted`
};

class Database {
  public:
    // Creates the file (0600) and its missing folders (0700) on first use: health data;
    // an existing file of ours readable by others is narrowed to 0600. Throws DbError, leaving the
    // file byte for byte as it was, when it is not an SQLite file, not ours, or newer.
    explicit Database(const std::string& path);

    Connection& connection() { return connection_; }
    const std::string& path() const { return connection_.path(); }
    const OpenReport& openReport() const { return report_; }
    // A second connection to the same file, for another thread (the recorder).
    Connection openAnotherConnection() const;
    // A server whose connection was lost (Connection::isLost: it stopped, the network
    // failed): connects again and checks that it is still ours, of this build's version.
    // Returns whether it had to. Throws DbError while the server cannot be reached (this
    // connection stays the lost one). Nothing on a file, whose connection is never lost.
    bool reconnectIfLost();

  private:
    Connection connection_;
    OpenReport report_;
};

// Throws DbError when the file behind `connection` is not ours or is newer than this
// build reads; returns its schema version. Only reads.
int checkOwnershipAndVersion(Connection& connection);

}  // namespace exo::db
