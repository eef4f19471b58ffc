#pragma once
// Exercises: the library (the paper's protocol is a read-only preset), an editor for a
// new exercise or a duplicate, a live preview of q_des(t) for both joints, and the check
// against the chosen subject's range of motion and the device's limits, in words.
// Saving is refused while the check finds a fault.
#include <optional>

#include <QWidget>

#include "ui/app/common/app_context.h"
#include "ui/app/common/database_reads.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/exercises/exercise_check.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableView;

namespace exo::ui {

class ExerciseEditor;
class ExerciseTableModel;
class TrajectoryPreview;

class ExercisesPage : public QWidget {
    Q_OBJECT
  public:
    explicit ExercisesPage(AppContext& context, QWidget* parent = nullptr);

    // Reads the library and the subjects again through the database worker, keeping the
    // selections; `refreshed` follows. Also on every exercisesChanged and subjectsChanged.
    void refresh();
    void selectExercise(const QString& name);
    // The subject the exercise is checked against; empty: the device's range only.
    void setCheckSubject(const QString& code);
    QTableView* library() const { return library_; }
    QString currentExerciseName() const;
    const ExerciseVerdict& verdict() const { return verdict_; }

  public slots:
    void newExercise();
    void duplicateExercise();
    // Sends the edited exercise to be stored ("Saving…" meanwhile; `saved` or `saveFailed`
    // follows); refused (returns false, says why) while invalid.
    bool save();

  signals:
    void exerciseSelected(const QString& name);
    void refreshed();
    void saved(const QString& name);
    void saveFailed();

  private:
    struct Library {
        std::vector<db::ExerciseRecord> exercises;
        std::vector<db::Subject> subjects;
    };
    using DeviceLimits = std::array<JointLimits, kJoints>;
    void showLibrary(Library library);
    void onStored(const db::ExerciseRecord& r, const DeviceLimits& limits,
                  const DbResult<Done>& result);
    QWidget* buildLibrary();
    QWidget* buildCheckPanel();
    void onLibrarySelection();
    void editCopy(db::ExerciseRecord record);
    void recheck();
    std::optional<db::Subject> checkSubject() const;
    QString uniqueName(const QString& base) const;

    AppContext& context_;
    QString select_next_;    // the exercise to select once the next read arrives
    QString check_subject_;  // the subject to check against once the subjects arrive
    bool saving_ = false;
    ExerciseCheck check_;
    ExerciseVerdict verdict_;
    std::vector<db::Subject> subjects_;
    ExerciseTableModel* model_ = nullptr;
    QTableView* library_ = nullptr;
    QPushButton* duplicate_button_ = nullptr;
    ExerciseEditor* editor_ = nullptr;
    QLabel* read_only_hint_ = nullptr;
    QComboBox* subject_combo_ = nullptr;
    QLabel* check_summary_ = nullptr;
    QLabel* check_problems_ = nullptr;
    TrajectoryPreview* preview_ = nullptr;
    QPushButton* save_button_ = nullptr;
    QLabel* save_status_ = nullptr;
};

}  // namespace exo::ui
