#include "ui/app/exercises/exercise_table_model.h"

#include "ui/app/common/units.h"
#include "ui/app/exercises/preset_text.h"

namespace exo::ui {

ExerciseTableModel::ExerciseTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ExerciseTableModel::setExercises(std::vector<db::ExerciseRecord> exercises) {
    beginResetModel();
    exercises_ = std::move(exercises);
    endResetModel();
}

int ExerciseTableModel::rowOf(const QString& name) const {
    for (size_t i = 0; i < exercises_.size(); ++i) {
        if (QString::fromStdString(exercises_[i].exercise.name) == name) return static_cast<int>(i);
    }
    return -1;
}

int ExerciseTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(exercises_.size());
}

int ExerciseTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ExerciseTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const db::ExerciseRecord& r = exercises_[static_cast<size_t>(index.row())];
    if (role == Qt::ToolTipRole && index.column() == Kind && r.is_preset) {
        return tr("Shipped with ExoRehab, read-only: duplicate it to change it");
    }
    if (role == Qt::ToolTipRole && !r.notes.empty()) {
        const QString source = PresetText::source(r);
        return source.isEmpty() ? PresetText::note(r)
                                : PresetText::note(r) + QStringLiteral("\n") + source;
    }
    if (role != Qt::DisplayRole) return {};
    switch (index.column()) {
        case Name:
            return QString::fromStdString(r.exercise.name);
        case Duration:
            return tr("%1 s").arg(formatNumber(r.exercise.duration, 0));
        case RampIn:
            return tr("%1 s").arg(formatNumber(r.ramp_in_s, 1));
        case Kind:
            return r.is_preset ? tr("preset") : tr("stored");
        default:
            return {};
    }
}

QVariant ExerciseTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case Name:
            return tr("Exercise");
        case Duration:
            return tr("Duration");
        case RampIn:
            return tr("Ramp-in");
        case Kind:
            return tr("Kind");
        default:
            return {};
    }
}

}  // namespace exo::ui
