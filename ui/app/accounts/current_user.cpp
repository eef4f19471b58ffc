#include "ui/app/accounts/current_user.h"

#include "ui/app/accounts/account_text.h"

namespace exo::ui {

bool CurrentUser::may(accounts::Permission permission) const {
    return actor_ && accounts::allows(actor_->role, permission);
}

QString CurrentUser::who() const {
    if (!actor_) return {};
    return AccountText::who(*actor_);
}

void CurrentUser::signIn(accounts::Actor actor) {
    actor_ = std::move(actor);
    emit changed();
}

void CurrentUser::signOut() {
    actor_.reset();
    emit changed();
}

}  // namespace exo::ui
