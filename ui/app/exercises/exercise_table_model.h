#pragma once
// The exercise library: name, duration, ramp-in, whether it is the shipped preset.
#include <vector>

#include <QAbstractTableModel>

#include "db/exercise_repository.h"

namespace exo::ui {

class ExerciseTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { Name, Duration, RampIn, Kind, ColumnCount };

    explicit ExerciseTableModel(QObject* parent = nullptr);
    void setExercises(std::vector<db::ExerciseRecord> exercises);
    const db::ExerciseRecord& exerciseAt(int row) const {
        return exercises_.at(static_cast<size_t>(row));
    }
    int rowOf(const QString& name) const;  // -1: none

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  private:
    std::vector<db::ExerciseRecord> exercises_;
};

}  // namespace exo::ui
