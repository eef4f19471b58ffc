#pragma once
// Every stored session, newest first, with its metrics (session_json.cpp summaryToJson,
// stored in SessionRecord::metrics_json): RMS error after 10 s per joint in degrees and
// peak |u| per joint in N m. data() formats for the screen; SortRole gives the raw value
// and SubjectRole the subject's code (the History page's filter).
#include <array>
#include <optional>
#include <vector>

#include <QAbstractTableModel>

#include "db/session_repository.h"

namespace exo::ui {

class HistoryTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column {
        Id,
        Started,
        Subject,
        Exercise,
        Controller,
        Backend,
        Status,
        EndReason,
        RmsShoulder,
        RmsElbow,
        PeakTorqueShoulder,
        PeakTorqueElbow,
        Note,
        ColumnCount
    };
    enum Role { SortRole = Qt::UserRole + 1, SubjectRole, SessionIdRole };

    // What the page reads from a session's metrics; absent values stay empty.
    struct Metrics {
        std::array<std::optional<double>, 2> rms_after_10s_rad;
        std::array<std::optional<double>, 2> peak_abs_u;
        std::optional<double> delta;
        std::optional<double> duration_s;
    };
    static Metrics parseMetrics(const std::optional<std::string>& json);

    explicit HistoryTableModel(QObject* parent = nullptr);
    void setSessions(std::vector<db::SessionRecord> sessions);
    const db::SessionRecord* session(int row) const;
    const Metrics* metrics(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  private:
    struct Row {
        db::SessionRecord record;
        Metrics metrics;
    };
    QVariant display(const Row& row, int column) const;
    QVariant sortKey(const Row& row, int column) const;

    std::vector<Row> rows_;
};

}  // namespace exo::ui
