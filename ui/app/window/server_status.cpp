#include "ui/app/window/server_status.h"

#include "ui/app/common/server_changes.h"

namespace exo::ui {

ServerStatus::ServerStatus(const ServerChanges& server, QWidget* parent) : QLabel(parent) {
    setObjectName(QStringLiteral("serverStatus"));
    setWordWrap(false);
    connect(&server, &ServerChanges::listeningChanged, this, &ServerStatus::showState);
    if (server.listening()) {
        showState(true);
    } else {
        setText(tr("Clinic server: connecting..."));
    }
}

void ServerStatus::showState(bool listening) {
    if (listening) {
        setText(tr("Clinic server: connected"));
        setToolTip(tr("Changes made on other stations appear here within a second."));
        setStyleSheet(QString());
        return;
    }
    setText(tr("Clinic server unreachable: trying again"));
    setToolTip(
        tr("A session running now goes on: its record is kept on this station and goes into "
           "the server by itself when the server is back."));
    setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
}

}  // namespace exo::ui
