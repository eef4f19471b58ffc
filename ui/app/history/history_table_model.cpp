#include "ui/app/history/history_table_model.h"

#include <nlohmann/json.hpp>

#include "ui/app/common/units.h"
#include "ui/report/controller_text.h"
#include "ui/report/event_text.h"
#include "ui/report/report_format.h"
#include "ui/report/session_text.h"

namespace exo::ui {
namespace {

QString formatOptional(const std::optional<double>& v, double scale, int decimals,
                       const QString& unit) {
    if (!v) return QStringLiteral("—");
    return QStringLiteral("%1 %2").arg(formatNumber(*v * scale, decimals), unit);
}

}  // namespace

HistoryTableModel::Metrics HistoryTableModel::parseMetrics(const std::optional<std::string>& json) {
    Metrics m;
    if (!json) return m;
    const auto j = nlohmann::json::parse(*json, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return m;
    m.duration_s = report_format::number(j, "duration_s", -1);
    m.delta = report_format::number(j, "delta", -1);
    for (int joint = 0; joint < 2; ++joint) {
        const auto k = static_cast<std::size_t>(joint);
        // Only an exercise longer than 10 s has an "after 10 s" figure.
        if (m.duration_s && *m.duration_s > 10.0) {
            m.rms_after_10s_rad[k] = report_format::number(j, "rms_error_after_10s", joint);
        }
        m.peak_abs_u[k] = report_format::number(j, "peak_abs_u", joint);
    }
    return m;
}

HistoryTableModel::HistoryTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void HistoryTableModel::setSessions(std::vector<db::SessionRecord> sessions) {
    beginResetModel();
    rows_.clear();
    rows_.reserve(sessions.size());
    for (auto& s : sessions) {
        Metrics m = parseMetrics(s.metrics_json);
        rows_.push_back({std::move(s), m});
    }
    endResetModel();
}

const db::SessionRecord* HistoryTableModel::session(int row) const {
    if (row < 0 || row >= rowCount()) return nullptr;
    return &rows_[static_cast<std::size_t>(row)].record;
}

const HistoryTableModel::Metrics* HistoryTableModel::metrics(int row) const {
    if (row < 0 || row >= rowCount()) return nullptr;
    return &rows_[static_cast<std::size_t>(row)].metrics;
}

int HistoryTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int HistoryTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant HistoryTableModel::display(const Row& row, int column) const {
    const db::SessionRecord& r = row.record;
    const Metrics& m = row.metrics;
    const QString deg = tr("°");
    const QString nm = tr("N m");
    switch (column) {
        case Id:
            return QVariant::fromValue(r.id);
        case Started:
            return SessionText::localTime(r.started_at);
        case Subject:
            return QString::fromStdString(r.subject_code);
        case Exercise:
            return QString::fromStdString(r.exercise_name);
        // As the Session page's pickers name them, not the stored keys.
        case Controller:
            return ControllerText::name(r.controller_kind);
        case Backend:
            return SessionText::backend(r.backend);
        case Status:
            return SessionText::status(r.status);
        case EndReason:
            return EventText::endReason(r.end_cause, r.end_reason);
        case RmsShoulder:
            return formatOptional(m.rms_after_10s_rad[0], toDegrees(1.0), 2, deg);
        case RmsElbow:
            return formatOptional(m.rms_after_10s_rad[1], toDegrees(1.0), 2, deg);
        case PeakTorqueShoulder:
            return formatOptional(m.peak_abs_u[0], 1.0, 1, nm);
        case PeakTorqueElbow:
            return formatOptional(m.peak_abs_u[1], 1.0, 1, nm);
        case Note:
            return QString::fromStdString(r.note);
        default:
            return {};
    }
}

QVariant HistoryTableModel::sortKey(const Row& row, int column) const {
    const Metrics& m = row.metrics;
    // Missing metrics sort below every value.
    auto number = [](const std::optional<double>& v) { return v ? *v : -1.0; };
    switch (column) {
        case Id:
            return QVariant::fromValue(row.record.id);
        case Started:
            return QString::fromStdString(row.record.started_at);
        case RmsShoulder:
            return number(m.rms_after_10s_rad[0]);
        case RmsElbow:
            return number(m.rms_after_10s_rad[1]);
        case PeakTorqueShoulder:
            return number(m.peak_abs_u[0]);
        case PeakTorqueElbow:
            return number(m.peak_abs_u[1]);
        default:
            return display(row, column);
    }
}

QVariant HistoryTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const Row& row = rows_[static_cast<std::size_t>(index.row())];
    switch (role) {
        case Qt::DisplayRole:
            return display(row, index.column());
        case SortRole:
            return sortKey(row, index.column());
        case SubjectRole:
            return QString::fromStdString(row.record.subject_code);
        case SessionIdRole:
            return QVariant::fromValue(row.record.id);
        case Qt::TextAlignmentRole:
            return index.column() >= RmsShoulder || index.column() == Id
                       ? QVariant(Qt::AlignRight | Qt::AlignVCenter)
                       : QVariant();
        case Qt::ToolTipRole:
            if ((index.column() == RmsShoulder || index.column() == RmsElbow) &&
                !row.metrics
                     .rms_after_10s_rad[static_cast<std::size_t>(index.column() - RmsShoulder)]) {
                return tr("No figure after 10 s: the exercise was not longer than 10 s.");
            }
            // The words, then the stored English text with its detail (a drive's message).
            if (index.column() == EndReason)
                return row.record.end_cause && row.record.end_reason
                           ? display(row, index.column()).toString() + QStringLiteral("\n") +
                                 QString::fromStdString(*row.record.end_reason)
                           : display(row, index.column());
            return {};
        default:
            return {};
    }
}

QVariant HistoryTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case Id:
            return tr("Session");
        case Started:
            return tr("Started");
        case Subject:
            return tr("Subject");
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
        case RmsShoulder:
            return tr("Shoulder RMS error\n(after 10 s)");
        case RmsElbow:
            return tr("Elbow RMS error\n(after 10 s)");
        case PeakTorqueShoulder:
            return tr("Shoulder\npeak |u|");
        case PeakTorqueElbow:
            return tr("Elbow\npeak |u|");
        case Note:
            return tr("Note");
        default:
            return {};
    }
}

}  // namespace exo::ui
