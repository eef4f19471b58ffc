// One subject, one device, one place: a session's advisory locks on a server refuse a second
// station, saying where the subject or drive is in use; they go with a dead station's
// connection, and the next station to open the database marks that station's session
// interrupted. A file has one station and locks nothing.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "db/audit_user.h"
#include "db/database.h"
#include "db/session_locks.h"
#include "db/session_repository.h"
#include "db/statement.h"
#include "db/subject_repository.h"
#include "db_test_support.h"
#include "engine_fixture.h"

namespace exo::db {
namespace {

// A running session of a new subject P-014, opened by station `station`: what the lock's
// holder writes once it holds the lock.
std::int64_t runningSessionOf(Database& db, const char* station, std::int64_t& subject_id) {
    const test::StationName name(station);
    SessionStart start;
    subject_id =
        SubjectRepository(db.connection()).add(test::subjectS2("P-014"), test::deviceLimits());
    start.subject_id = subject_id;
    start.exercise_name = "paper";
    start.controller_kind = "nn-itsm";
    start.backend = "can:can0";
    return SessionRepository(db.connection()).begin(start);
}

class SessionLocksOnServer : public test::OnServer {};

SessionLockRequest requestFor(std::int64_t subject_id, std::vector<std::uint32_t> drives = {}) {
    return SessionLockRequest{subject_id, "P-014", std::move(drives)};
}

// verifies: RC-64
TEST_F(SessionLocksOnServer, ASecondStationIsRefusedTheSubjectAndToldWhere) {
    Database room2(location());
    std::int64_t subject = 0;
    runningSessionOf(room2, "room-2", subject);
    std::optional<SessionLocks> held;
    held.emplace(SessionLocks::take(room2.connection(), requestFor(subject)));
    EXPECT_EQ(held->held(), 1u);
    EXPECT_TRUE(subjectLockHeld(room2.connection(), subject));

    Database room1(location());  // a live station's session stays running
    EXPECT_EQ(room1.openReport().sessions_interrupted, 0);
    try {
        SessionLocks::take(room1.connection(), requestFor(subject));
        FAIL() << "a second station took the subject";
    } catch (const SessionLockRefused& e) {
        EXPECT_NE(std::string(e.what()).find("subject P-014 is in a session on station 'room-2' "
                                             "since "),
                  std::string::npos)
            << e.what();
    }
    held.reset();  // the session ended: the subject is free
    EXPECT_FALSE(subjectLockHeld(room1.connection(), subject));
    EXPECT_EQ(SessionLocks::take(room1.connection(), requestFor(subject)).held(), 1u);
}

// verifies: RC-64
TEST_F(SessionLocksOnServer, ADriveInASessionIsRefusedAndNoLockIsKeptOfARefusal) {
    Database room2(location());
    std::int64_t subject = 0;
    runningSessionOf(room2, "room-2", subject);
    room2.connection()
        .prepare(
            "INSERT INTO commissioning (station, backend, user_id, ok, outcome, "
            "no_patient_confirmed, shoulder_serial, elbow_serial, record) VALUES ('room-2', "
            "'can:can0', ?, 1, 'homed', 'dialog', 1001, 1002, '{}')")
        .bind(1, kBeforeAccountsUserId)
        .run();
    const SessionLocks held =
        SessionLocks::take(room2.connection(), requestFor(subject, {1001, 1002}));
    EXPECT_EQ(held.held(), 3u);

    Database room1(location());
    std::int64_t other =
        SubjectRepository(room1.connection()).add(test::subjectS2("P-020"), test::deviceLimits());
    try {
        SessionLocks::take(room1.connection(), SessionLockRequest{other, "P-020", {2001, 1002}});
        FAIL() << "a second station took drive 1002";
    } catch (const SessionLockRefused& e) {
        EXPECT_NE(std::string(e.what()).find("the drive with serial number 1002 is in a session "
                                             "on station 'room-2' since "),
                  std::string::npos)
            << e.what();
    }
    // All or none: the refused request kept neither P-020 nor drive 2001.
    EXPECT_FALSE(subjectLockHeld(room2.connection(), other));
    EXPECT_EQ(
        SessionLocks::take(room2.connection(), SessionLockRequest{other, "P-020", {2001}}).held(),
        2u);
}

// A station that dies (its connection ends: here the server ends it, as its keepalives would)
// leaves its session running with no lock: the next station to open marks it interrupted.
// verifies: RC-64
TEST_F(SessionLocksOnServer, ADeadStationsLocksGoAndItsSessionIsMarkedInterrupted) {
    Database room2(location());
    std::int64_t subject = 0;
    const std::int64_t session = runningSessionOf(room2, "room-2", subject);
    const SessionLocks held = SessionLocks::take(room2.connection(), requestFor(subject));
    const std::int64_t pid = room2.connection().queryInt("SELECT pg_backend_pid()");
    {
        Connection admin(superuserUri(), Connection::Mode::ReadWrite);
        admin.prepare("SELECT pg_terminate_backend(CAST(? AS INTEGER))").bind(1, pid).step();
        // Its locks go when the backend has exited, a moment after the signal.
        for (int i = 0; i < 1000; ++i) {
            Statement alive = admin.prepare(
                "SELECT count(*) FROM pg_stat_activity WHERE pid = CAST(? AS INTEGER)");
            alive.bind(1, pid).step();
            if (alive.getInt(0) == 0) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
    Database room1(location());
    EXPECT_EQ(room1.openReport().sessions_interrupted, 1);
    EXPECT_EQ(SessionRepository(room1.connection()).get(session).status,
              SessionStatus::Interrupted);
    EXPECT_EQ(SessionLocks::take(room1.connection(), requestFor(subject)).held(), 1u);
}

// verifies: RC-64
TEST(SessionLocksOnAFile, AFileHasOneStationAndLocksNothing) {
    test::TempDir dir;
    Database db(dir.file("db.sqlite"));
    std::int64_t subject = 0;
    runningSessionOf(db, "room-2", subject);
    const SessionLocks a = SessionLocks::take(db.connection(), requestFor(subject, {1001}));
    EXPECT_EQ(a.held(), 0u);
    EXPECT_FALSE(subjectLockHeld(db.connection(), subject));
}

}  // namespace
}  // namespace exo::db
