// The server's change notices (schema 15) heard by a ChangeListener, on the tests' own
// PostgreSQL server (label `server`): what arrives after a commit on another connection,
// nothing after a rollback, the ids, and a listener Lost when the server stops.
#include <poll.h>

#include <chrono>

#include "db/change_listener.h"
#include "db/database.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "db/transaction.h"
#include "engine_fixture.h"

namespace exo::db::test {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// Waits for the socket as an event loop would (at most until `deadline`); false on timeout.
bool waitReady(const ChangeListener& listener, Clock::time_point deadline) {
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now()).count();
    if (left <= 0 || listener.socket() < 0) return false;
    pollfd fd{listener.socket(), static_cast<short>(listener.wantsWrite() ? POLLOUT : POLLIN), 0};
    return ::poll(&fd, 1, static_cast<int>(left)) > 0;
}

void waitListening(ChangeListener& listener) {
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    listener.advance();
    while (listener.state() == ChangeListener::State::Connecting && waitReady(listener, deadline)) {
        listener.advance();
    }
    ASSERT_EQ(listener.state(), ChangeListener::State::Listening) << listener.error();
}

// The notices of `table` that arrive within `within` (returns as soon as `want` have).
std::vector<ChangeNotice> collect(ChangeListener& listener, const std::string& table,
                                  milliseconds within, std::size_t want = 1) {
    std::vector<ChangeNotice> out;
    const auto deadline = Clock::now() + within;
    while (out.size() < want && waitReady(listener, deadline)) {
        for (ChangeNotice& n : listener.advance()) {
            if (n.table == table) out.push_back(std::move(n));
        }
        if (listener.state() == ChangeListener::State::Lost) break;
    }
    return out;
}

class ChangeListenerTest : public OnEachEngine {};

TEST_P(ChangeListenerTest, ANoticeArrivesAfterACommitOnAnotherConnection) {
    Database db(location());
    EXPECT_FALSE(db.connection().isLost());
    ChangeListener listener(location());
    waitListening(listener);
    const std::int64_t id = SubjectRepository(db.connection()).add(subjectS2(), deviceLimits());
    const auto notices = collect(listener, "subject", milliseconds(2000));
    ASSERT_EQ(notices.size(), 1u);
    EXPECT_EQ(notices[0].op, ChangeNotice::Op::Insert);
    EXPECT_EQ(notices[0].id, id);
    EXPECT_EQ(notices[0].subject_id, id);
}

TEST_P(ChangeListenerTest, NothingArrivesAfterARollback) {
    Database db(location());
    ChangeListener listener(location());
    waitListening(listener);
    {
        Transaction tx(db.connection());
        SubjectRepository(db.connection()).add(subjectS2("S2-rolled-back"), deviceLimits());
    }  // rolled back
    EXPECT_TRUE(collect(listener, "subject", milliseconds(300)).empty());
    // The listener still hears: the next commit's notice is the first it gets.
    const std::int64_t id =
        SubjectRepository(db.connection()).add(subjectS2("S2-kept"), deviceLimits());
    const auto notices = collect(listener, "subject", milliseconds(2000), 2);
    ASSERT_EQ(notices.size(), 1u);
    EXPECT_EQ(notices[0].id, id);
}

TEST_P(ChangeListenerTest, ASessionsAndItsFitsNoticesCarryItsSubject) {
    Database db(location());
    ChangeListener listener(location());
    waitListening(listener);
    const std::int64_t session_id = beginSession(db);
    const std::int64_t subject_id = db.connection().queryInt(
        "SELECT subject_id FROM session WHERE id = " + std::to_string(session_id));
    db.connection().exec("UPDATE session SET note = 'seen' WHERE id = " +
                         std::to_string(session_id));
    const auto notices = collect(listener, "session", milliseconds(2000), 2);
    ASSERT_EQ(notices.size(), 2u);
    EXPECT_EQ(notices[0].op, ChangeNotice::Op::Insert);
    EXPECT_EQ(notices[1].op, ChangeNotice::Op::Update);
    for (const ChangeNotice& n : notices) {
        EXPECT_EQ(n.id, session_id);
        EXPECT_EQ(n.subject_id, subject_id);
    }
    // A fit names its session and, looked up, the session's subject.
    db.connection().exec(
        "INSERT INTO session_impedance (session_id, from_assessment, estimator_version) VALUES (" +
        std::to_string(session_id) + ", 0, 1)");
    const auto fit = collect(listener, "session_impedance", milliseconds(2000));
    ASSERT_EQ(fit.size(), 1u);
    EXPECT_EQ(fit[0].id, session_id);
    EXPECT_EQ(fit[0].subject_id, subject_id);
    db.connection().exec("DELETE FROM exercise WHERE name = 'paper'");
    const auto removed = collect(listener, "exercise", milliseconds(2000));
    ASSERT_EQ(removed.size(), 1u);
    EXPECT_EQ(removed[0].op, ChangeNotice::Op::Delete);
    EXPECT_EQ(removed[0].subject_id, 0);
}

TEST_P(ChangeListenerTest, IsLostWhenTheServerStopsAndHearsAgainOnceReopened) {
    Database db(location());
    ChangeListener listener(location());
    waitListening(listener);
    server()->stop();
    EXPECT_TRUE(db.connection().isLost());  // seen without a statement failing first
    EXPECT_TRUE(collect(listener, "subject", milliseconds(5000)).empty());
    EXPECT_EQ(listener.state(), ChangeListener::State::Lost);
    EXPECT_FALSE(listener.error().empty());
    EXPECT_EQ(listener.socket(), -1);
    // A listener opened while the server is down is Lost at once or on its first advance.
    ChangeListener refused(location());
    collect(refused, "subject", milliseconds(2000));
    EXPECT_EQ(refused.state(), ChangeListener::State::Lost);
    server()->start();
    ChangeListener again(location());
    waitListening(again);
    Database reopened(location());
    SubjectRepository(reopened.connection()).add(subjectS2(), deviceLimits());
    EXPECT_EQ(collect(again, "subject", milliseconds(2000)).size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Server, ChangeListenerTest,
                         ::testing::Values(::exo::db::test::Engine::Postgres),
                         ::exo::db::test::engineName);

TEST(ChangeNoticeText, IdsAreParsedAndOtherPayloadsDropped) {
    const auto n = parseChangeNotice(R"({"table":"session","op":"update","id":12,"subject_id":3})");
    ASSERT_TRUE(n);
    EXPECT_EQ(n->table, "session");
    EXPECT_EQ(n->op, ChangeNotice::Op::Update);
    EXPECT_EQ(n->id, 12);
    EXPECT_EQ(n->subject_id, 3);
    const auto fit = parseChangeNotice(
        R"({"table":"session_impedance","op":"delete","id":4,"subject_id":null})");
    ASSERT_TRUE(fit);
    EXPECT_EQ(fit->subject_id, 0);
    EXPECT_FALSE(parseChangeNotice("not json"));
    EXPECT_FALSE(parseChangeNotice(R"({"table":"subject","op":"insert"})"));
    EXPECT_FALSE(parseChangeNotice(R"({"table":"subject","op":"truncate","id":1})"));
    EXPECT_FALSE(parseChangeNotice(R"(["subject"])"));
}

}  // namespace
}  // namespace exo::db::test
