// ChangeListener over libpq's asynchronous calls: PQconnectPoll to connect, PQsendQuery for
// the LISTEN, PQconsumeInput and PQnotifies to read; none of them waits on the network.
#include <fmt/format.h>
#include <libpq-fe.h>

#include "db/change_listener.h"
#include "db/engine.h"
#include "db/migration_change_notices.h"

namespace exo::db {

struct ChangeListener::Impl {
    PGconn* conn = nullptr;
    State state = State::Connecting;
    PostgresPollingStatusType polling = PGRES_POLLING_WRITING;  // libpq's first wait
    bool listen_sent = false;
    bool flushing = false;  // the LISTEN is not all sent yet
    std::string error;

    // Closed only with the object: the caller's notifier on the socket may outlive this call.
    void lose(std::string why) {
        if (state == State::Lost) return;
        state = State::Lost;
        error = why.empty() ? "the connection to the server was lost" : std::move(why);
        while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    }
    void connect();
    void sendListen();
    void read(std::vector<ChangeNotice>& out);
};

namespace {
void ignoreNotice(void*, const char*) {}
}  // namespace

ChangeListener::ChangeListener(const std::string& uri) : impl_(std::make_unique<Impl>()) {
    impl_->conn = engine::startPostgres(uri, "exorehab listener");
    if (PQstatus(impl_->conn) == CONNECTION_BAD) {
        impl_->lose(PQerrorMessage(impl_->conn));
        return;
    }
    PQsetNoticeProcessor(impl_->conn, ignoreNotice, nullptr);
}

ChangeListener::~ChangeListener() {
    if (impl_->conn) PQfinish(impl_->conn);
}

ChangeListener::State ChangeListener::state() const { return impl_->state; }

int ChangeListener::socket() const {
    return impl_->state == State::Lost ? -1 : PQsocket(impl_->conn);
}

bool ChangeListener::wantsWrite() const {
    if (impl_->state != State::Connecting) return false;
    return impl_->listen_sent ? impl_->flushing : impl_->polling == PGRES_POLLING_WRITING;
}

const std::string& ChangeListener::error() const { return impl_->error; }

void ChangeListener::Impl::connect() {
    polling = PQconnectPoll(conn);
    if (polling == PGRES_POLLING_FAILED) return lose(PQerrorMessage(conn));
    if (polling == PGRES_POLLING_OK) sendListen();
}

void ChangeListener::Impl::sendListen() {
    if (PQsetnonblocking(conn, 1) != 0 ||
        PQsendQuery(conn, fmt::format("LISTEN {}", kChangeChannel).c_str()) == 0) {
        return lose(PQerrorMessage(conn));
    }
    listen_sent = true;
    const int flushed = PQflush(conn);
    if (flushed < 0) return lose(PQerrorMessage(conn));
    flushing = flushed == 1;
}

void ChangeListener::Impl::read(std::vector<ChangeNotice>& out) {
    if (PQconsumeInput(conn) == 0) return lose(PQerrorMessage(conn));
    while (PQisBusy(conn) == 0) {
        PGresult* result = PQgetResult(conn);
        if (!result) break;
        const bool ok = PQresultStatus(result) == PGRES_COMMAND_OK;
        PQclear(result);
        if (!ok) return lose(PQerrorMessage(conn));  // the LISTEN refused
        if (state == State::Connecting) state = State::Listening;
    }
    while (PGnotify* n = PQnotifies(conn)) {
        if (auto notice = parseChangeNotice(n->extra)) out.push_back(std::move(*notice));
        PQfreemem(n);
    }
    if (PQstatus(conn) == CONNECTION_BAD) lose(PQerrorMessage(conn));
}

std::vector<ChangeNotice> ChangeListener::advance() {
    std::vector<ChangeNotice> notices;
    Impl& i = *impl_;
    if (i.state == State::Lost) return notices;
    if (!i.listen_sent) {
        i.connect();
        if (!i.listen_sent) return notices;  // still connecting, or lost
    }
    if (i.flushing) {
        const int flushed = PQflush(i.conn);
        if (flushed < 0) {
            i.lose(PQerrorMessage(i.conn));
            return notices;
        }
        i.flushing = flushed == 1;
        if (i.flushing) return notices;
    }
    i.read(notices);
    return notices;
}

}  // namespace exo::db
