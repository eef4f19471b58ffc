#pragma once
// In place of the controls once a session has ended: its status and end reason, the RMS
// error after the transient per joint (degrees), the peak torque, the time to the
// sliding surface, the warm start, and the therapist's note saved with the session.
#include <cstdint>

#include <QString>
#include <QWidget>

class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace exo::services {
struct RecordedReport;
}

namespace exo::ui {

class SessionSummaryCard : public QWidget {
    Q_OBJECT
  public:
    explicit SessionSummaryCard(QWidget* parent = nullptr);

    void show(const services::RecordedReport& report);
    void showError(const QString& error);  // the session could not start
    void clear();                          // no session shown
    QString noteText() const;
    std::int64_t sessionId() const { return session_id_; }
    void setSaveResult(const QString& text);

  signals:
    void saveNoteRequested(std::int64_t session_id, const QString& text);
    void newSessionRequested();

  private:
    QLabel* title_ = nullptr;
    QLabel* body_ = nullptr;
    QLabel* saved_ = nullptr;
    QPlainTextEdit* note_ = nullptr;
    QPushButton* save_ = nullptr;
    QPushButton* again_ = nullptr;
    std::int64_t session_id_ = 0;
};

}  // namespace exo::ui
