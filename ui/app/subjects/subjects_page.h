#pragma once
// Subjects: a searchable, sortable table; add, edit, archive through the form; under
// it the selected subject's sessions and learned-weight versions.
#include <cstdint>
#include <optional>

#include <QWidget>

#include "ui/app/common/app_context.h"
#include "ui/app/common/database_reads.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;

namespace exo::ui {

class HistoryTableModel;
class ImpedanceTrendPanel;
class SubjectFormDialog;
class SubjectTableModel;
class WeightsHistoryModel;

class SubjectsPage : public QWidget {
    Q_OBJECT
  public:
    explicit SubjectsPage(AppContext& context, QWidget* parent = nullptr);

    // Reads the subjects again through the database worker (and the selected one's
    // history), keeping the selection; `refreshed` follows. Also on every subjectsChanged.
    void refresh();
    void selectSubject(const QString& code);
    QString currentSubjectCode() const;
    // The open add/edit form, if any (tests drive it).
    SubjectFormDialog* openForm() const { return form_; }
    ImpedanceTrendPanel* impedanceTrend() const { return impedance_; }

  public slots:
    void addSubject();
    void editSubject();
    void toggleArchived();

  signals:
    void subjectSelected(const QString& code);  // empty: none
    void refreshed();
    void historyShown(const QString& code);  // the subject's sessions and weights arrived

  private:
    QTableView* makeTable(const QString& name, const QString& accessible);
    void openFormFor(const std::optional<db::Subject>& existing);
    void onSelectionChanged();
    void refreshHistory();
    const db::Subject* currentSubject() const;

    AppContext& context_;
    QString select_next_;             // the code to select once the next read arrives
    std::int64_t shown_history_ = 0;  // whose sessions the lower tables show
    SubjectTableModel* model_ = nullptr;
    QSortFilterProxyModel* proxy_ = nullptr;
    HistoryTableModel* sessions_ = nullptr;
    WeightsHistoryModel* weights_ = nullptr;
    QLineEdit* search_ = nullptr;
    QCheckBox* show_archived_ = nullptr;
    QTableView* table_ = nullptr;
    QPushButton* edit_button_ = nullptr;
    QPushButton* archive_button_ = nullptr;
    QLabel* history_title_ = nullptr;
    QLabel* read_error_ = nullptr;
    SubjectFormDialog* form_ = nullptr;
    ImpedanceTrendPanel* impedance_ = nullptr;
};

}  // namespace exo::ui
