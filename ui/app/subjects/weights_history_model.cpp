#include "ui/app/subjects/weights_history_model.h"

#include <QLocale>

#include "ui/report/session_text.h"

namespace exo::ui {

WeightsHistoryModel::WeightsHistoryModel(QObject* parent) : QAbstractTableModel(parent) {}

void WeightsHistoryModel::setWeights(std::vector<db::WeightsRecord> weights) {
    beginResetModel();
    weights_ = std::move(weights);
    endResetModel();
}

int WeightsHistoryModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(weights_.size());
}

int WeightsHistoryModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant WeightsHistoryModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount() || role != Qt::DisplayRole) return {};
    const db::WeightsRecord& w = weights_[static_cast<size_t>(index.row())];
    switch (index.column()) {
        case Version:
            return w.version;
        case Controller:
            return QString::fromStdString(w.controller_kind);
        case FromSession:
            if (!w.session_id) return tr("not from a session");
            if (w.fromFinishedSession()) return tr("#%1").arg(*w.session_id);
            // Kept, but a session that did not complete is only used on purpose.
            return tr("#%1 (%2: not offered by default)")
                .arg(*w.session_id)
                .arg(w.session_status ? SessionText::status(*w.session_status) : tr("unknown"));
        case Saved:
            return SessionText::localTime(w.created_at);
        case Size:
            return QLocale().formattedDataSize(static_cast<qint64>(w.blob.size()));
        default:
            return {};
    }
}

QVariant WeightsHistoryModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case Version:
            return tr("Version");
        case Controller:
            return tr("Controller");
        case FromSession:
            return tr("From session");
        case Saved:
            return tr("Saved");
        case Size:
            return tr("Size");
        default:
            return {};
    }
}

}  // namespace exo::ui
