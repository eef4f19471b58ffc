#pragma once
// One subject, one device, one place (issue 28): on a clinic server a session holds an
// advisory lock on its subject and on each of its drives (by serial number, from the
// station's commissioning record) from before anything is enabled until it ends. The locks
// belong to the connection, so the server drops them when a station dies (its keepalives and
// tcp_user_timeout, db/pg_engine.cpp, notice a dead peer within 30 s). A second station that
// tries is refused, told where the subject or drive is in use. A file (SQLite) has one station:
// nothing is locked there.
#include <cstdint>
#include <string>
#include <vector>

#include "db/connection.h"
#include "db/db_error.h"

namespace exo::db {

struct SessionLockRequest {
    std::int64_t subject_id = 0;
    std::string subject_code;
    std::vector<std::uint32_t> drive_serials;  // empty: no drive to lock (a simulator)
};

// "subject P-014 is in a session on station 'room-2' since 10:31"
class SessionLockRefused : public DbError {
  public:
    using DbError::DbError;
};

// Whether some connection to the server holds the subject's lock: a station is running a
// session of it (pg_locks; nothing is taken). Always false on a file.
bool subjectLockHeld(Connection& connection, std::int64_t subject_id);

class SessionLocks {
  public:
    // Takes every lock or none: throws SessionLockRefused naming what is in use and where.
    static SessionLocks take(Connection& connection, const SessionLockRequest& request);

    SessionLocks(SessionLocks&& other) noexcept;
    SessionLocks& operator=(SessionLocks&&) = delete;
    SessionLocks(const SessionLocks&) = delete;
    SessionLocks& operator=(const SessionLocks&) = delete;
    ~SessionLocks();  // releases them (a lost connection has released them already)

    std::size_t held() const { return held_.size(); }

  private:
    struct Key {
        std::int32_t kind;
        std::int32_t id;
    };
    explicit SessionLocks(Connection* c) : c_(c) {}
    bool tryTake(Key key);
    void releaseAll() noexcept;

    Connection* c_;
    std::vector<Key> held_;
};

}  // namespace exo::db
