#pragma once
// History: every stored session with its status, end reason and metrics, filterable by
// subject and sortable; opening one shows its plots from the stored log (read on a worker,
// HistoryLogLoader); "Export CSV..." writes its log (services::exportSessionCsv, on a
// worker too). The PDF reports' buttons (HistoryReportActions) sit in the same row.
#include <cstdint>
#include <memory>

#include <QWidget>

#include "services/report/session_series.h"
#include "ui/app/common/app_context.h"
#include "ui/app/common/database_reads.h"

class QComboBox;
class QFileDialog;
class QHBoxLayout;
class QLabel;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;

namespace exo::ui {

class HistoryLogLoader;
class HistoryPlots;
class HistoryReportActions;
class HistoryTableModel;

class HistoryPage : public QWidget {
    Q_OBJECT
  public:
    explicit HistoryPage(AppContext& context, QWidget* parent = nullptr);

    // Reads the sessions and subjects again through the database worker (also each time
    // the page is shown, and when the worker announces a change); `refreshed` follows.
    void refresh();
    // "" shows every subject.
    void filterBySubject(const QString& code);
    // Starts loading its plots; false for a session not in the table.
    bool openSession(std::int64_t session_id);
    std::int64_t openSessionId() const { return open_id_; }
    // Writes the open session's CSV to `path` on a worker; the status line says the rows
    // written or the error. False when no session is open or an export is running.
    bool exportCsvTo(const QString& path);
    // The "Export CSV..." dialog, while it is open (tests answer it).
    QFileDialog* exportDialog() const { return export_dialog_; }
    HistoryPlots* plots() const { return plots_; }
    // The row of actions: Open, Export CSV..., the PDF reports.
    QHBoxLayout* actionRow() const { return actions_; }
    // The PDF buttons: the open session's report, the subject's progress report.
    HistoryReportActions* reports() const { return reports_; }

  signals:
    void refreshed();
    void sessionLoaded(std::int64_t session_id);
    void exportFinished(bool ok, const QString& message);

  protected:
    void showEvent(QShowEvent* event) override;

  private:
    void showSessions(SessionList list);
    void onLoaded(const std::shared_ptr<const report::SessionSeries>& series);
    void openSelected();
    void askExportPath();
    void updateButtons();
    std::int64_t selectedSessionId() const;
    int modelRow(std::int64_t session_id) const;

    AppContext& context_;
    HistoryTableModel* model_ = nullptr;
    QSortFilterProxyModel* proxy_ = nullptr;
    QComboBox* subject_combo_ = nullptr;
    QTableView* table_ = nullptr;
    QPushButton* open_button_ = nullptr;
    QPushButton* export_button_ = nullptr;
    QHBoxLayout* actions_ = nullptr;
    QLabel* open_title_ = nullptr;
    QLabel* status_ = nullptr;
    HistoryPlots* plots_ = nullptr;
    HistoryReportActions* reports_ = nullptr;
    HistoryLogLoader* loader_ = nullptr;
    QFileDialog* export_dialog_ = nullptr;
    std::int64_t open_id_ = 0;
    bool exporting_ = false;
};

}  // namespace exo::ui
