#pragma once
// The clinic server's state in the window's status bar, in plain words, while the database is
// a server: connected, or unreachable and being tried again, with what that means for a
// session (it goes on, its record kept on this station until the server is back and takes it:
// pending_rescue_import.h). A file has no such line.
#include <QLabel>

namespace exo::ui {

class ServerChanges;

class ServerStatus : public QLabel {
    Q_OBJECT
  public:
    ServerStatus(const ServerChanges& server, QWidget* parent = nullptr);

  private:
    void showState(bool listening);
};

}  // namespace exo::ui
