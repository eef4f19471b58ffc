#include "ui/app/session/server_notice.h"

#include "ui/app/common/server_changes.h"

namespace exo::ui {

ServerNotice::ServerNotice(const ServerChanges* server, QWidget* parent)
    : QLabel(tr("The clinic server is unreachable. A session goes on: its record is kept on this "
                "station and goes into the server by itself when the server is back."),
             parent) {
    setObjectName(QStringLiteral("sessionServerNotice"));
    setWordWrap(true);
    setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    hide();
    if (server != nullptr) {
        connect(server, &ServerChanges::listeningChanged, this,
                [this](bool listening) { setVisible(!listening); });
    }
}

}  // namespace exo::ui
