#pragma once
// On the Session page, beside the controls, while a clinic server is unreachable: what that
// means for a session, in words (the status bar's line says only that it is unreachable).
// Hidden on a file, and while the server is heard.
#include <QLabel>

namespace exo::ui {

class ServerChanges;

class ServerNotice : public QLabel {
    Q_OBJECT
  public:
    // `server`: nullptr on a file (never shown).
    explicit ServerNotice(const ServerChanges* server, QWidget* parent = nullptr);
};

}  // namespace exo::ui
