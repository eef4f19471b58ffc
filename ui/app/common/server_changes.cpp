#include "ui/app/common/server_changes.h"

#include <algorithm>
#include <exception>
#include <set>
#include <utility>

#include <QSocketNotifier>

#include "db/change_listener.h"
#include "ui/app/common/database_worker.h"

namespace exo::ui {
namespace {

constexpr int kFirstRetryMs = 1000;
constexpr int kLongestRetryMs = 30000;
constexpr int kConnectTimeoutMs = 10000;  // the engine's connect_timeout

using Change = DatabaseWorker::Change;

// The signal a table's change is announced by, with the id it carries (0: not one
// record's); false for a table no page shows.
bool changeOf(const db::ChangeNotice& n, Change& change, qint64& id) {
    if (n.table == "subject") {
        change = Change::Subjects;
        id = n.id;
    } else if (n.table == "exercise") {
        change = Change::Exercises;
        id = n.id;
    } else if (n.table == "session" || n.table == "session_impedance") {
        change = Change::Sessions;
        id = n.subject_id;  // the signal carries the subject's id
    } else if (n.table == "learned_weights") {
        change = Change::Weights;
        id = n.subject_id;
    } else if (n.table == "audit") {
        change = Change::Audit;
        id = 0;
    } else {
        return false;
    }
    return true;
}

}  // namespace

ServerChanges::ServerChanges(std::string uri, DatabaseWorker& worker, QObject* parent)
    : QObject(parent), uri_(std::move(uri)), worker_(worker) {
    retry_.setSingleShot(true);
    connect(&retry_, &QTimer::timeout, this, &ServerChanges::open);
    connect_deadline_.setSingleShot(true);
    connect(&connect_deadline_, &QTimer::timeout, this, &ServerChanges::lose);
    open();
}

ServerChanges::~ServerChanges() {
    notifier_.reset();  // before the socket it watches closes
}

void ServerChanges::open() {
    notifier_.reset();
    listener_.reset();
    try {
        listener_ = std::make_unique<db::ChangeListener>(uri_);
    } catch (const std::exception&) {  // a URI the worker's own connection refuses too
        return lose();
    }
    connect_deadline_.start(kConnectTimeoutMs);
    onReady();  // the first step needs no wait
}

void ServerChanges::onReady() {
    if (!listener_) return;
    const std::vector<db::ChangeNotice> notices = listener_->advance();
    // One announcement per signal and id in what arrived together (an edit's audit rows).
    std::set<std::pair<Change, qint64>> changes;
    for (const db::ChangeNotice& n : notices) {
        Change change;
        qint64 id = 0;
        if (changeOf(n, change, id)) changes.emplace(change, id);
    }
    for (const auto& [change, id] : changes) worker_.announce(change, id);
    switch (listener_->state()) {
        case db::ChangeListener::State::Lost:
            return lose();
        case db::ChangeListener::State::Listening:
            if (!listening_) {
                connect_deadline_.stop();
                listening_ = true;
                backoff_ms_ = kFirstRetryMs;
                // First said (the window's own connection is opened again on it), then every
                // page told to re-read.
                emit listeningChanged(true);
                for (Change c : {Change::Subjects, Change::Exercises, Change::Sessions,
                                 Change::Weights, Change::Audit}) {
                    worker_.announce(c, 0);
                }
            }
            break;
        case db::ChangeListener::State::Connecting:
            break;
    }
    watchSocket();
}

// A new notifier when the socket or the direction changed (libpq may change both while
// connecting); afterwards it is one readable socket for the connection's life.
void ServerChanges::watchSocket() {
    const int fd = listener_->socket();
    const auto type = listener_->wantsWrite() ? QSocketNotifier::Write : QSocketNotifier::Read;
    if (notifier_ && notifier_->socket() == fd && notifier_->type() == type) return;
    notifier_ = std::make_unique<QSocketNotifier>(fd, type);
    connect(notifier_.get(), &QSocketNotifier::activated, this, &ServerChanges::onReady);
}

void ServerChanges::lose() {
    connect_deadline_.stop();
    notifier_.reset();
    listener_.reset();
    retry_.start(backoff_ms_);
    backoff_ms_ = std::min(backoff_ms_ * 2, kLongestRetryMs);
    if (listening_) {
        listening_ = false;
        emit listeningChanged(false);
    }
}

}  // namespace exo::ui
