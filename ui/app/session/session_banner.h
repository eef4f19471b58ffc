#pragma once
// While a session runs and another page is open, a strip keeps it in view: its state and
// times in plain words, a button back to the Session page, and the emergency stop (the
// Session page's own e-stop). The stop stays one click away from every page. It floats over
// the right of the header and tab rows (the space right of the tabs, where nothing is
// clicked), so that showing it moves nothing under the user's mouse.
#include <QWidget>

class QLabel;
class QPushButton;
class QTabWidget;
class QTimer;

namespace exo::ui {

class SessionPage;

class SessionBanner : public QWidget {
    Q_OBJECT
  public:
    // Hidden until a session runs with another page of `pages` open. `parent`: the window's
    // central widget, holding `header` (the first row) above `pages`.
    SessionBanner(SessionPage& page, QTabWidget& pages, QLabel& header, QWidget* parent);

    QString line() const;

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void follow();  // shown or hidden, and the line, from the page (4 times a second)
    void place();   // over the right of the header and tab rows

    QLabel& header_;
    SessionPage& page_;
    QTabWidget& pages_;
    QLabel* line_ = nullptr;
    QPushButton* show_ = nullptr;
    QPushButton* estop_ = nullptr;
    QTimer* timer_ = nullptr;
};

}  // namespace exo::ui
