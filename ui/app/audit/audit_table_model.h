#pragma once
// The audit trail's rows, newest first: time (local, the locale's format), user, action in
// words, object, what changed. data() words them (AuditText); IdRole gives the row's id.
#include <vector>

#include <QAbstractTableModel>

#include "db/audit_log.h"
#include "ui/app/audit/audit_end_causes.h"

namespace exo::ui {

class AuditTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { Id, Time, User, Action, Object, Changes, ColumnCount };
    enum Role { IdRole = Qt::UserRole + 1, ActionRole };

    explicit AuditTableModel(QObject* parent = nullptr);
    // Oldest first, as db::audit::list gives them; shown newest first. `ends`: the end rows'
    // session causes (readAuditEndCauses), for their words.
    void setRows(std::vector<db::AuditRow> rows, AuditEndCauses ends = {});

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  private:
    std::vector<db::AuditRow> rows_;  // newest first
    AuditEndCauses ends_;
};

}  // namespace exo::ui
