#pragma once
// One subject's learned-weight versions, newest first, with the session each came from.
#include <vector>

#include <QAbstractTableModel>

#include "db/weights_repository.h"

namespace exo::ui {

class WeightsHistoryModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { Version, Controller, FromSession, Saved, Size, ColumnCount };

    explicit WeightsHistoryModel(QObject* parent = nullptr);
    void setWeights(std::vector<db::WeightsRecord> weights);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  private:
    std::vector<db::WeightsRecord> weights_;
};

}  // namespace exo::ui
