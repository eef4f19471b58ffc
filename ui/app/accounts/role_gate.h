#pragma once
// What the logged-in role may not do is disabled, with the role it needs in the tooltip.
namespace exo::accounts {
enum class Permission;
}
class QWidget;

namespace exo::ui {

class CurrentUser;

// Enables `w` when `enabled` and the user's role allows `permission`; when the role is what
// stops it, the tooltip says which role it needs (else the tooltip is cleared).
void gateByRole(QWidget* w, const CurrentUser& user, accounts::Permission permission,
                bool enabled = true);

}  // namespace exo::ui
