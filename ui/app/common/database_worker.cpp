#include "ui/app/common/database_worker.h"

#include <exception>

#include <sqlite3.h>

#include <QThread>

#include "db/db_error.h"
#include "services/accounts/permission_denied.h"
#include "ui/app/accounts/account_text.h"
#include "ui/app/common/server_changes.h"

namespace exo::ui {

void fillError(QString& error, ValidationIssues& issues, bool& busy) {
    try {
        throw;
    } catch (const accounts::PermissionDenied& e) {
        error = AccountText::refused(e.permission());  // the role it needs, in words
    } catch (const accounts::AccountRefused& e) {
        error = AccountText::problems(e.problems()).join(QLatin1Char(' '));
    } catch (const db::ValidationError& e) {
        error = QString::fromUtf8(e.what());
        issues = e.issues();
    } catch (const InvalidInput& e) {
        error = QString::fromUtf8(e.what());
        issues = e.issues();
    } catch (const db::DbError& e) {
        error = QString::fromUtf8(e.what());
        busy = e.sqliteCode() == SQLITE_BUSY || e.sqliteCode() == SQLITE_LOCKED;
    } catch (const std::exception& e) {
        error = QString::fromUtf8(e.what());
    } catch (...) {
        error = QStringLiteral("unknown error");
    }
    if (error.isEmpty()) error = QStringLiteral("error");
}

db::Connection& DatabaseWorker::Link::get() {
    // A server restarted: a new connection, so the pages' reads (server_changes.h) succeed.
    if (connection_ && connection_->isLost()) connection_.reset();
    if (!connection_) {
        db::Connection c(path_, db::Connection::Mode::ReadWrite);
        c.configureForWriting();
        connection_.emplace(std::move(c));
    }
    return *connection_;
}

DatabaseWorker::DatabaseWorker(db::Database& database, QObject* parent)
    : QObject(parent), link_(std::make_shared<Link>(database.path())) {
    thread_ = new QThread(this);
    thread_->setObjectName(QStringLiteral("database worker"));
    backend_ = new QObject;
    backend_->moveToThread(thread_);
    thread_->start();
    if (database.connection().isServer()) {
        server_changes_ = new ServerChanges(database.path(), *this, this);
    }
}

DatabaseWorker::~DatabaseWorker() {
    thread_->quit();
    thread_->wait();
    delete backend_;  // its thread has stopped: nothing runs there any more
}

void DatabaseWorker::announce(Change change, qint64 id) {
    switch (change) {
        case Change::Subjects:
            emit subjectsChanged(id);
            break;
        case Change::Exercises:
            emit exercisesChanged(id);
            break;
        case Change::Sessions:
            emit sessionsChanged(id);
            break;
        case Change::Weights:
            emit weightsChanged(id);
            break;
        case Change::Audit:
            emit auditChanged();
            break;
    }
}

void DatabaseWorker::post(std::function<Reply(Link&)> job) {
    ++pending_;
    emit pendingChanged(pending_);
    QMetaObject::invokeMethod(backend_, [this, job = std::move(job), link = link_] {
        Reply reply = job(*link);
        // Queued to this object, on the GUI thread; dropped if this is destroyed first.
        QMetaObject::invokeMethod(
            this,
            [this, reply = std::move(reply)] {
                --pending_;
                emit pendingChanged(pending_);
                reply();
            },
            Qt::QueuedConnection);
    });
}

}  // namespace exo::ui
