#pragma once
// The fields of one exercise: name, each joint's sinusoid, duration, ramp-in, notes.
// A stored exercise is shown with its fields disabled (sessions refer to it as it was);
// a new one or a duplicate is editable.
#include <QWidget>

#include "db/exercise_repository.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace exo::ui {

class JointSinusoidEditor;

class ExerciseEditor : public QWidget {
    Q_OBJECT
  public:
    explicit ExerciseEditor(QWidget* parent = nullptr);

    void setRecord(const db::ExerciseRecord& record, bool editable);
    // The record as shown; for a stored one, exactly the stored values.
    db::ExerciseRecord record() const;
    bool isEditable() const { return editable_; }
    void setNameError(const QString& message);
    void setRampInError(const QString& message);

  signals:
    void changed();

  private:
    void updateStartText();

    db::ExerciseRecord shown_;  // what setRecord() gave (keeps what the fields round)
    bool editable_ = false;
    QLineEdit* name_ = nullptr;
    QLabel* name_error_ = nullptr;
    std::array<JointSinusoidEditor*, kJoints> joints_{};
    QDoubleSpinBox* duration_ = nullptr;
    QDoubleSpinBox* ramp_in_ = nullptr;
    QLabel* ramp_in_error_ = nullptr;
    QLineEdit* notes_ = nullptr;
    QLabel* start_ = nullptr;
};

}  // namespace exo::ui
