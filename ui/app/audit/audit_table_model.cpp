#include "ui/app/audit/audit_table_model.h"

#include <algorithm>

#include "ui/app/audit/audit_text.h"
#include "ui/report/session_text.h"

namespace exo::ui {

AuditTableModel::AuditTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void AuditTableModel::setRows(std::vector<db::AuditRow> rows, AuditEndCauses ends) {
    beginResetModel();
    rows_ = std::move(rows);
    ends_ = std::move(ends);
    std::reverse(rows_.begin(), rows_.end());
    endResetModel();
}

int AuditTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int AuditTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant AuditTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const db::AuditRow& r = rows_[static_cast<std::size_t>(index.row())];
    if (role == IdRole) return QVariant::fromValue<qint64>(r.id);
    if (role == ActionRole) return QString::fromStdString(r.action);
    if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
    switch (index.column()) {
        case Id:
            return QString::number(r.id);
        case Time:
            return SessionText::localTime(r.t_utc, true);
        case User:
            return QString::fromStdString(r.user_name);
        case Action:
            return AuditText::action(r.action);
        case Object:
            return AuditText::object(r);
        case Changes: {  // the stored JSON in the tooltip, for a technical reader
            if (role == Qt::ToolTipRole) return QString::fromStdString(r.changes);
            const auto end = ends_.find(r.id);
            return AuditText::changes(
                r.action, r.changes,
                end == ends_.end() ? std::nullopt : std::optional<db::EndCause>(end->second));
        }
        default:
            return {};
    }
}

QVariant AuditTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case Id:
            return tr("Row");
        case Time:
            return tr("Time");
        case User:
            return tr("User");
        case Action:
            return tr("Action");
        case Object:
            return tr("Concerns");
        case Changes:
            return tr("What changed");
        default:
            return {};
    }
}

}  // namespace exo::ui
