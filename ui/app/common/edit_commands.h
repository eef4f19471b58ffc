#pragma once
// The pages' edits as QUndoCommands (Subsurface's commands/): each one writes through the
// database worker and announces what changed; undo writes the inverse. The first write
// is the page's own request (so that a refusal stays on its form); the command is pushed
// once that write succeeded, and its first redo() does nothing. Each write goes through
// services/records as whoever is logged in when it runs (an undo is the undoer's act), so
// the audit trail names them.
#include <functional>

#include <QString>
#include <QUndoCommand>

#include "db/exercise_repository.h"
#include "db/subject_repository.h"
#include "services/accounts/actor.h"
#include "ui/app/common/database_worker.h"

namespace exo::ui {

class CurrentUser;

class WorkerCommand : public QUndoCommand {
  public:
    void undo() override { write(inverse()); }
    void redo() override;

  protected:
    using Write = std::function<void(db::Connection&, const accounts::Actor&)>;
    WorkerCommand(DatabaseWorker& worker, const CurrentUser& user, const QString& text,
                  DatabaseWorker::Change change)
        : QUndoCommand(text), worker_(worker), user_(user), change_(change) {}
    virtual Write forward() const = 0;
    virtual Write inverse() const = 0;

  private:
    void write(Write job);

    DatabaseWorker& worker_;
    const CurrentUser& user_;
    DatabaseWorker::Change change_;
    bool stored_ = true;  // the page has already done the first write
};

using DeviceLimits = std::array<JointLimits, kJoints>;

class AddSubjectCommand : public WorkerCommand {
  public:
    AddSubjectCommand(DatabaseWorker& worker, const CurrentUser& user, db::Subject subject,
                      const DeviceLimits& limits);

  protected:
    Write forward() const override;
    Write inverse() const override;

  private:
    db::Subject subject_;
    DeviceLimits limits_;
};

class EditSubjectCommand : public WorkerCommand {
  public:
    EditSubjectCommand(DatabaseWorker& worker, const CurrentUser& user, db::Subject before,
                       db::Subject after, const DeviceLimits& limits);

  protected:
    Write forward() const override;
    Write inverse() const override;

  private:
    db::Subject before_, after_;
    DeviceLimits limits_;
};

class ArchiveSubjectCommand : public WorkerCommand {
  public:
    ArchiveSubjectCommand(DatabaseWorker& worker, const CurrentUser& user, std::string code,
                          bool archived);

  protected:
    Write forward() const override;
    Write inverse() const override;

  private:
    std::string code_;
    bool archived_;
};

class AddExerciseCommand : public WorkerCommand {
  public:
    AddExerciseCommand(DatabaseWorker& worker, const CurrentUser& user, db::ExerciseRecord record,
                       const DeviceLimits& limits);

  protected:
    Write forward() const override;
    Write inverse() const override;

  private:
    db::ExerciseRecord record_;
    DeviceLimits limits_;
};

}  // namespace exo::ui
