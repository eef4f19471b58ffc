#pragma once
// The pages' database work, off the GUI thread: one QObject on its own QThread owning its
// own connection to the file (WAL: it reads while the recorder writes). A request is a
// job run there; its result comes back queued to the GUI thread, to a callback that is
// dropped when its receiver is gone. Changes are announced by the typed signals below,
// to which the models and pages subscribe (Subsurface's notifier): no page refreshes
// another by hand. The session run keeps its own recorder connection. On a server, the
// other stations' changes are announced too (server_changes.h).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <QObject>
#include <QPointer>
#include <QString>

#include "core/validation/validation_issue.h"
#include "db/connection.h"
#include "db/database.h"

class QThread;

namespace exo::ui {

class ServerChanges;

// What a request gave: its value, or why it gave none (typed issues for bad input).
template <typename T>
struct DbResult {
    std::optional<T> value;
    QString error;            // empty when it succeeded; the layer's English text otherwise
    ValidationIssues issues;  // the refusal as data (empty when not a validation)
    bool busy = false;        // the file stayed locked by another writer past the timeout
    bool ok() const { return error.isEmpty(); }
};

struct Done {};  // the value of a write that returns nothing

class DatabaseWorker : public QObject {
    Q_OBJECT
  public:
    // Opens its connection (another one to `database`'s file) on its own thread.
    explicit DatabaseWorker(db::Database& database, QObject* parent = nullptr);
    ~DatabaseWorker() override;  // finishes the job in progress, drops the rest

    // Runs `job` on the worker's thread; then `done(result)` on this (the GUI) thread,
    // unless `receiver` was destroyed meanwhile.
    template <typename T>
    void request(QObject* receiver, std::function<T(db::Connection&)> job,
                 std::function<void(DbResult<T>)> done);

    // Requests sent and not yet answered.
    int pending() const { return pending_; }
    // What hears the other stations' changes on a server; nullptr on a file.
    ServerChanges* serverChanges() const { return server_changes_; }

    enum class Change { Subjects, Exercises, Sessions, Weights, Audit };
    // Emits the change's signal (after a write here, or a session's end, which its own
    // recorder connection wrote).
    void announce(Change change, qint64 id);
    // A write nobody waits on (an undo or a redo) that was refused: `what` it was.
    void reportFailure(const QString& what, const QString& error) { emit writeFailed(what, error); }

  signals:
    void pendingChanged(int pending);
    // Announcements of what changed in the file (0: not one record's).
    void subjectsChanged(qint64 subject_id);
    void exercisesChanged(qint64 exercise_id);
    void sessionsChanged(qint64 subject_id);
    void weightsChanged(qint64 subject_id);
    // Rows were appended to the audit trail (a login, a lock; edits announce their own).
    void auditChanged();
    void writeFailed(const QString& what, const QString& error);

  private:
    using Reply = std::function<void()>;  // runs on the GUI thread
    // The worker thread's connection, opened on first use there; throws db::DbError.
    class Link {
      public:
        explicit Link(std::string path) : path_(std::move(path)) {}
        db::Connection& get();

      private:
        std::string path_;
        std::optional<db::Connection> connection_;
    };
    void post(std::function<Reply(Link&)> job);

    QThread* thread_ = nullptr;
    QObject* backend_ = nullptr;  // lives on thread_
    std::shared_ptr<Link> link_;  // used on thread_ only
    int pending_ = 0;
    ServerChanges* server_changes_ = nullptr;  // a child: on the GUI thread
};

// The error parts of a result, for any T (defined in the .cpp for the exception types).
void fillError(QString& error, ValidationIssues& issues, bool& busy);

template <typename T>
void DatabaseWorker::request(QObject* receiver, std::function<T(db::Connection&)> job,
                             std::function<void(DbResult<T>)> done) {
    QPointer<QObject> to(receiver);
    post([job = std::move(job), done = std::move(done), to](Link& link) -> Reply {
        auto result = std::make_shared<DbResult<T>>();
        try {
            result->value = job(link.get());
        } catch (...) {
            fillError(result->error, result->issues, result->busy);  // rethrows inside
        }
        return [done, to, result] {
            if (to) done(std::move(*result));
        };
    });
}

}  // namespace exo::ui
