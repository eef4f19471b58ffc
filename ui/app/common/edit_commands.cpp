#include "ui/app/common/edit_commands.h"

#include <utility>

#include <QCoreApplication>

#include "services/records/exercise_records.h"
#include "services/records/subject_records.h"
#include "ui/app/accounts/current_user.h"

namespace exo::ui {
namespace {

QString code(const db::Subject& s) { return QString::fromStdString(s.code); }

}  // namespace

void WorkerCommand::redo() {
    if (std::exchange(stored_, false)) return;
    write(forward());
}

void WorkerCommand::write(Write job) {
    const QString what = text();
    if (!user_.signedIn()) {  // the window is covered then: nobody to name
        worker_.reportFailure(
            what, QCoreApplication::translate("exo::ui::EditCommands", "nobody is logged in"));
        return;
    }
    worker_.request<Done>(
        &worker_,
        [job = std::move(job), actor = user_.actor()](db::Connection& c) {
            job(c, actor);
            return Done{};
        },
        [w = &worker_, change = change_, what](DbResult<Done> r) {
            if (!r.ok()) {
                w->reportFailure(what, r.error);
                return;
            }
            w->announce(change, 0);
        });
}

AddSubjectCommand::AddSubjectCommand(DatabaseWorker& worker, const CurrentUser& user,
                                     db::Subject subject, const DeviceLimits& limits)
    : WorkerCommand(
          worker, user,
          QCoreApplication::translate("exo::ui::EditCommands", "Add subject %1").arg(code(subject)),
          DatabaseWorker::Change::Subjects),
      subject_(std::move(subject)),
      limits_(limits) {}

WorkerCommand::Write AddSubjectCommand::forward() const {
    return [s = subject_, l = limits_](db::Connection& c, const accounts::Actor& a) {
        records::SubjectRecords(c, a).add(s, l);
    };
}

WorkerCommand::Write AddSubjectCommand::inverse() const {
    return [code = subject_.code](db::Connection& c, const accounts::Actor& a) {
        records::SubjectRecords(c, a).remove(code);
    };
}

EditSubjectCommand::EditSubjectCommand(DatabaseWorker& worker, const CurrentUser& user,
                                       db::Subject before, db::Subject after,
                                       const DeviceLimits& limits)
    : WorkerCommand(
          worker, user,
          QCoreApplication::translate("exo::ui::EditCommands", "Edit subject %1").arg(code(after)),
          DatabaseWorker::Change::Subjects),
      before_(std::move(before)),
      after_(std::move(after)),
      limits_(limits) {}

WorkerCommand::Write EditSubjectCommand::forward() const {
    return [s = after_, l = limits_](db::Connection& c, const accounts::Actor& a) {
        records::SubjectRecords(c, a).update(s, l);
    };
}

WorkerCommand::Write EditSubjectCommand::inverse() const {
    return [s = before_, l = limits_](db::Connection& c, const accounts::Actor& a) {
        records::SubjectRecords(c, a).update(s, l);
    };
}

ArchiveSubjectCommand::ArchiveSubjectCommand(DatabaseWorker& worker, const CurrentUser& user,
                                             std::string code, bool archived)
    : WorkerCommand(
          worker, user,
          (archived ? QCoreApplication::translate("exo::ui::EditCommands", "Archive subject %1")
                    : QCoreApplication::translate("exo::ui::EditCommands", "Unarchive subject %1"))
              .arg(QString::fromStdString(code)),
          DatabaseWorker::Change::Subjects),
      code_(std::move(code)),
      archived_(archived) {}

WorkerCommand::Write ArchiveSubjectCommand::forward() const {
    return [code = code_, a = archived_](db::Connection& c, const accounts::Actor& actor) {
        records::SubjectRecords(c, actor).setArchived(code, a);
    };
}

WorkerCommand::Write ArchiveSubjectCommand::inverse() const {
    return [code = code_, a = archived_](db::Connection& c, const accounts::Actor& actor) {
        records::SubjectRecords(c, actor).setArchived(code, !a);
    };
}

AddExerciseCommand::AddExerciseCommand(DatabaseWorker& worker, const CurrentUser& user,
                                       db::ExerciseRecord record, const DeviceLimits& limits)
    : WorkerCommand(worker, user,
                    QCoreApplication::translate("exo::ui::EditCommands", "Add exercise %1")
                        .arg(QString::fromStdString(record.exercise.name)),
                    DatabaseWorker::Change::Exercises),
      record_(std::move(record)),
      limits_(limits) {}

WorkerCommand::Write AddExerciseCommand::forward() const {
    return [r = record_, l = limits_](db::Connection& c, const accounts::Actor& a) {
        records::ExerciseRecords(c, a).add(r, l);
    };
}

WorkerCommand::Write AddExerciseCommand::inverse() const {
    return [name = record_.exercise.name](db::Connection& c, const accounts::Actor& a) {
        records::ExerciseRecords(c, a).remove(name);
    };
}

}  // namespace exo::ui
