#include "ui/app/accounts/role_gate.h"

#include <QWidget>

#include "ui/app/accounts/account_text.h"
#include "ui/app/accounts/current_user.h"

namespace exo::ui {

void gateByRole(QWidget* w, const CurrentUser& user, accounts::Permission permission,
                bool enabled) {
    const bool allowed = user.may(permission);
    w->setEnabled(enabled && allowed);
    // A disabled widget shows its tooltip too (Qt delivers ToolTip events to it).
    w->setToolTip(allowed ? QString() : AccountText::needsRole(permission));
}

}  // namespace exo::ui
