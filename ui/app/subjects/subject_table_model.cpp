#include "ui/app/subjects/subject_table_model.h"

#include "ui/app/common/units.h"

namespace exo::ui {

SubjectTableModel::SubjectTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void SubjectTableModel::setSubjects(std::vector<db::Subject> subjects) {
    beginResetModel();
    subjects_ = std::move(subjects);
    endResetModel();
}

int SubjectTableModel::rowOf(const QString& code) const {
    for (size_t i = 0; i < subjects_.size(); ++i) {
        if (QString::fromStdString(subjects_[i].code) == code) return static_cast<int>(i);
    }
    return -1;
}

int SubjectTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(subjects_.size());
}

int SubjectTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString SubjectTableModel::formatRange(const std::optional<db::RangeOfMotion>& rom) {
    if (!rom) return tr("device range");
    return tr("%1 to %2").arg(formatDegrees(rom->min), formatDegrees(rom->max));
}

QString SubjectTableModel::formatSex(char sex) {
    if (sex == 'F') return tr("F");
    if (sex == 'M') return tr("M");
    return QStringLiteral("?");
}

QString SubjectTableModel::formatSide(const std::optional<std::string>& side) {
    if (!side) return tr("not given");
    return *side == "left" ? tr("left") : tr("right");
}

QVariant SubjectTableModel::display(const db::Subject& s, int column) const {
    switch (column) {
        case Code:
            return QString::fromStdString(s.code);
        case Sex:
            return formatSex(s.sex);
        case BirthYear:
            return s.birth_year;
        case Mass:
            return tr("%1 kg").arg(formatNumber(s.body_mass_kg, 1));
        case Height:
            return tr("%1 m").arg(formatNumber(s.height_m, 2));
        case DominantSide:
            return formatSide(s.dominant_side);
        case RomShoulder:
            return formatRange(s.rom[0]);
        case RomElbow:
            return formatRange(s.rom[1]);
        case Status:
            return s.archived ? tr("archived") : tr("active");
        default:
            return {};
    }
}

QVariant SubjectTableModel::sortValue(const db::Subject& s, int column) const {
    switch (column) {
        case Mass:
            return s.body_mass_kg;
        case Height:
            return s.height_m;
        case BirthYear:
            return s.birth_year;
        case RomShoulder:
            return s.rom[0] ? s.rom[0]->max - s.rom[0]->min : 1e9;
        case RomElbow:
            return s.rom[1] ? s.rom[1]->max - s.rom[1]->min : 1e9;
        default:
            return display(s, column);
    }
}

QVariant SubjectTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const db::Subject& s = subjects_[static_cast<size_t>(index.row())];
    if (role == Qt::DisplayRole) return display(s, index.column());
    if (role == SortRole) return sortValue(s, index.column());
    if (role == Qt::TextAlignmentRole &&
        (index.column() == Mass || index.column() == Height || index.column() == BirthYear)) {
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    }
    if (role == Qt::ToolTipRole && !s.notes.empty()) return QString::fromStdString(s.notes);
    return {};
}

QVariant SubjectTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case Code:
            return tr("Code");
        case Sex:
            return tr("Sex");
        case BirthYear:
            return tr("Born");
        case Mass:
            return tr("Body mass");
        case Height:
            return tr("Height");
        case DominantSide:
            return tr("Dominant side");
        case RomShoulder:
            return tr("Shoulder range");
        case RomElbow:
            return tr("Elbow range");
        case Status:
            return tr("Status");
        default:
            return {};
    }
}

}  // namespace exo::ui
