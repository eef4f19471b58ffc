#pragma once
// While a session runs and another page is open, a strip above the pages keeps it in view:
// its state and times in plain words, a button back to the Session page, and the emergency
// stop (the Session page's own e-stop). The stop stays one click away from every page.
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
    // Hidden until a session runs with another page of `pages` open.
    SessionBanner(SessionPage& page, QTabWidget& pages, QWidget* parent);

    QString line() const;

  private:
    void follow();  // shown or hidden, and the line, from the page (4 times a second)

    SessionPage& page_;
    QTabWidget& pages_;
    QLabel* line_ = nullptr;
    QPushButton* show_ = nullptr;
    QPushButton* estop_ = nullptr;
    QTimer* timer_ = nullptr;
};

}  // namespace exo::ui
