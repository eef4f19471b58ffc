#pragma once
// One subject's sessions, newest first: when, what, on what, how it ended.
#include <vector>

#include <QAbstractTableModel>

#include "db/session_repository.h"

namespace exo::ui {

class SessionHistoryModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { Id, Started, Exercise, Controller, Backend, Status, EndReason, ColumnCount };

    explicit SessionHistoryModel(QObject* parent = nullptr);
    void setSessions(std::vector<db::SessionRecord> sessions);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    static QString formatStatus(db::SessionStatus status);
    // "2025-03-04 10:12" from the stored UTC ISO time, shown in local time.
    static QString formatTime(const std::string& iso_utc);

  private:
    std::vector<db::SessionRecord> sessions_;
};

}  // namespace exo::ui
