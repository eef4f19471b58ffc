#pragma once
// The History page's PDF buttons: "Session report (PDF)..." for the open session and
// "Progress report (PDF)..." for a subject (the one the page is filtered by, else the open
// session's). Each asks for a file (a non-native QFileDialog, opened with open() so tests
// can answer it), then loads the data and renders the PDF on a worker thread
// (QtConcurrent) over its own connection: a 10-minute session's report takes longer than
// a frame, and the GUI thread never waits on it.
#include <cstdint>

#include <QObject>
#include <QString>

class QFileDialog;
class QHBoxLayout;
class QPushButton;
class QWidget;

namespace exo::ui {

class CurrentUser;

class HistoryReportActions : public QObject {
    Q_OBJECT
  public:
    // Adds the two buttons to `row`; `database_path`: the file the workers open.
    // `user`: who exports (the reports are recorded in the audit trail under their name).
    HistoryReportActions(QString database_path, const CurrentUser& user, QHBoxLayout* row,
                         QWidget* parent);

    // What the buttons act on; 0 / "" when nothing is open or chosen.
    void setTargets(std::int64_t session_id, const QString& subject_code);
    // Render straight to `path` on a worker. False when there is no target or a report
    // is being written.
    bool writeSessionReport(const QString& path);
    bool writeProgressReport(const QString& path);
    bool busy() const { return busy_; }
    QFileDialog* dialog() const { return dialog_; }
    QPushButton* sessionButton() const { return session_button_; }
    QPushButton* progressButton() const { return progress_button_; }

  signals:
    void started(const QString& message);
    void finished(bool ok, const QString& message);

  private:
    void askPath(bool session);
    void updateButtons();

    QString database_path_;
    const CurrentUser& user_;
    QWidget* parent_;
    QPushButton* session_button_ = nullptr;
    QPushButton* progress_button_ = nullptr;
    QFileDialog* dialog_ = nullptr;
    std::int64_t session_id_ = 0;
    QString subject_;
    bool busy_ = false;
};

}  // namespace exo::ui
