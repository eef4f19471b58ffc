#include "ui/app/session_history_model.h"

#include <QDateTime>

namespace exo::ui {

SessionHistoryModel::SessionHistoryModel(QObject* parent) : QAbstractTableModel(parent) {}

void SessionHistoryModel::setSessions(std::vector<db::SessionRecord> sessions) {
    beginResetModel();
    sessions_ = std::move(sessions);
    endResetModel();
}

int SessionHistoryModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(sessions_.size());
}

int SessionHistoryModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString SessionHistoryModel::formatStatus(db::SessionStatus status) {
    switch (status) {
        case db::SessionStatus::Running:
            return tr("running");
        case db::SessionStatus::Completed:
            return tr("completed");
        case db::SessionStatus::Aborted:
            return tr("aborted");
        case db::SessionStatus::Interrupted:
            return tr("interrupted");
    }
    return {};
}

QString SessionHistoryModel::formatTime(const std::string& iso_utc) {
    const QDateTime t = QDateTime::fromString(QString::fromStdString(iso_utc), Qt::ISODateWithMs);
    if (!t.isValid()) return QString::fromStdString(iso_utc);
    return t.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"));
}

QVariant SessionHistoryModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount() || role != Qt::DisplayRole) return {};
    const db::SessionRecord& s = sessions_[static_cast<size_t>(index.row())];
    switch (index.column()) {
        case Id:
            return QVariant::fromValue(static_cast<qlonglong>(s.id));
        case Started:
            return formatTime(s.started_at);
        case Exercise:
            return QString::fromStdString(s.exercise_name);
        case Controller:
            return QString::fromStdString(s.controller_kind);
        case Backend:
            return QString::fromStdString(s.backend);
        case Status:
            return formatStatus(s.status);
        case EndReason:
            return QString::fromStdString(s.end_reason.value_or(""));
        default:
            return {};
    }
}

QVariant SessionHistoryModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case Id:
            return tr("Session");
        case Started:
            return tr("Started");
        case Exercise:
            return tr("Exercise");
        case Controller:
            return tr("Controller");
        case Backend:
            return tr("Backend");
        case Status:
            return tr("Status");
        case EndReason:
            return tr("End reason");
        default:
            return {};
    }
}

}  // namespace exo::ui
