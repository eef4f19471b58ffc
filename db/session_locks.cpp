#include "db/session_locks.h"

#include <ctime>
#include <optional>

#include <fmt/format.h>

#include "db/advisory_locks.h"
#include "db/statement.h"
#include "db/utc_time.h"

namespace exo::db {
namespace {

// "10:31" in the station's own time zone when the session began today, else
// "2026-12-24 10:31": what the therapist reads off the clock on the wall.
std::string localStart(const std::string& started_at_utc) {
    const auto t = parseIsoUtc(started_at_utc);
    if (!t) return started_at_utc;
    const std::time_t when = std::chrono::system_clock::to_time_t(*t);
    const std::time_t now = std::time(nullptr);
    std::tm w{}, n{};
    localtime_r(&when, &w);
    localtime_r(&now, &n);
    char text[32];
    const bool today = w.tm_year == n.tm_year && w.tm_yday == n.tm_yday;
    std::strftime(text, sizeof text, today ? "%H:%M" : "%Y-%m-%d %H:%M", &w);
    return text;
}

struct Holder {
    std::string station;
    std::string since;
};

std::string where(const std::optional<Holder>& h) {
    if (!h) return "another station (its session is being opened)";
    return fmt::format("station '{}' since {}", h->station, localStart(h->since));
}

// The running session of the subject, as the station that holds the lock has recorded it.
std::optional<Holder> subjectHolder(Connection& c, std::int64_t subject_id) {
    Statement st = c.prepare(
        "SELECT coalesce(station, 'unnamed'), started_at FROM session WHERE subject_id = ? AND "
        "status = 'running' ORDER BY id DESC LIMIT 1");
    st.bind(1, subject_id);
    if (!st.step()) return std::nullopt;
    return Holder{st.getText(0), st.getText(1)};
}

// A running session on a station whose commissioning records name the drive.
std::optional<Holder> driveHolder(Connection& c, std::uint32_t serial) {
    Statement st = c.prepare(
        "SELECT coalesce(s.station, 'unnamed'), s.started_at FROM session s WHERE s.status = "
        "'running' AND s.station IN (SELECT station FROM commissioning WHERE shoulder_serial = ? "
        "OR elbow_serial = ?) ORDER BY s.id DESC LIMIT 1");
    st.bind(1, static_cast<std::int64_t>(serial)).bind(2, static_cast<std::int64_t>(serial));
    if (!st.step()) return std::nullopt;
    return Holder{st.getText(0), st.getText(1)};
}

}  // namespace

bool subjectLockHeld(Connection& connection, std::int64_t subject_id) {
    if (!connection.isServer()) return false;
    // The two-key form shows as objsubid 2, its keys as the oids classid and objid.
    Statement st = connection.prepare(
        "SELECT count(*) FROM pg_locks WHERE locktype = 'advisory' AND granted AND objsubid = 2 "
        "AND classid = CAST(? AS OID) AND objid = CAST(? AS OID)");
    st.bind(1, static_cast<std::int64_t>(AdvisoryLock::Subject))
        .bind(2, static_cast<std::int64_t>(
                     static_cast<std::uint32_t>(static_cast<std::int32_t>(subject_id))));
    st.step();
    return st.getInt(0) > 0;
}

SessionLocks SessionLocks::take(Connection& connection, const SessionLockRequest& request) {
    SessionLocks locks(&connection);
    if (!connection.isServer()) return locks;
    // The second key is 32 bits: an id or serial past that wraps, which can only make two
    // things share a lock (a refusal to explain), never let two sessions share one thing.
    if (!locks.tryTake({static_cast<std::int32_t>(AdvisoryLock::Subject),
                        static_cast<std::int32_t>(request.subject_id)})) {
        throw SessionLockRefused(fmt::format("subject {} is in a session on {}",
                                             request.subject_code,
                                             where(subjectHolder(connection, request.subject_id))));
    }
    for (const std::uint32_t serial : request.drive_serials) {
        if (!locks.tryTake({static_cast<std::int32_t>(AdvisoryLock::Drive),
                            static_cast<std::int32_t>(serial)})) {
            throw SessionLockRefused(
                fmt::format("the drive with serial number {} is in a session on {}", serial,
                            where(driveHolder(connection, serial))));
        }
    }
    return locks;
}

SessionLocks::SessionLocks(SessionLocks&& other) noexcept
    : c_(other.c_), held_(std::move(other.held_)) {
    other.held_.clear();
}

SessionLocks::~SessionLocks() { releaseAll(); }

bool SessionLocks::tryTake(Key key) {
    Statement st = c_->prepare(
        "SELECT CASE WHEN pg_try_advisory_lock(CAST(? AS INTEGER), CAST(? AS INTEGER)) THEN 1 "
        "ELSE 0 END");
    st.bind(1, key.kind).bind(2, key.id);
    st.step();
    if (st.getInt(0) != 1) return false;
    held_.push_back(key);
    return true;
}

void SessionLocks::releaseAll() noexcept {
    for (const Key& key : held_) {
        try {
            Statement st =
                c_->prepare("SELECT pg_advisory_unlock(CAST(? AS INTEGER), CAST(? AS INTEGER))");
            st.bind(1, key.kind).bind(2, key.id);
            st.step();
        } catch (...) {  // the connection is gone: the server has released them with it
            break;
        }
    }
    held_.clear();
}

}  // namespace exo::db
