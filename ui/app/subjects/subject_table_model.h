#pragma once
// The subjects as a table: one row a subject, formatted for reading (m, kg, degrees);
// SortRole gives the raw value so that sorting is numeric.
#include <vector>

#include <QAbstractTableModel>

#include "db/subject_repository.h"

namespace exo::ui {

class SubjectTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column {
        Code,
        Sex,
        BirthYear,
        Mass,
        Height,
        DominantSide,
        RomShoulder,
        RomElbow,
        Status,
        ColumnCount
    };
    static constexpr int SortRole = Qt::UserRole;

    explicit SubjectTableModel(QObject* parent = nullptr);

    void setSubjects(std::vector<db::Subject> subjects);
    const db::Subject& subjectAt(int row) const { return subjects_.at(static_cast<size_t>(row)); }
    // -1 when no subject has this code.
    int rowOf(const QString& code) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    // "0° to 130°", or "device range" when the therapist set none.
    static QString formatRange(const std::optional<db::RangeOfMotion>& rom);
    static QString formatSex(char sex);
    static QString formatSide(const std::optional<std::string>& side);

  private:
    QVariant display(const db::Subject& s, int column) const;
    QVariant sortValue(const db::Subject& s, int column) const;

    std::vector<db::Subject> subjects_;
};

}  // namespace exo::ui
