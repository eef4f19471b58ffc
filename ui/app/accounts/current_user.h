#pragma once
// Who is logged in at this window (the Actor the service gave at login), for the pages to
// pass with their requests so that the audit rows name them, and for the window to show
// them and hide what their role may not do.
#include <optional>

#include <QObject>
#include <QString>

#include "services/accounts/actor.h"
#include "services/accounts/role.h"

namespace exo::ui {

class CurrentUser : public QObject {
    Q_OBJECT
  public:
    using QObject::QObject;

    bool signedIn() const { return actor_.has_value(); }
    // Only while signedIn().
    const accounts::Actor& actor() const { return *actor_; }
    // Whether the role allows it; false when nobody is logged in.
    bool may(accounts::Permission permission) const;
    // "Anna Martin (therapist)"; empty when nobody is logged in.
    QString who() const;

    void signIn(accounts::Actor actor);
    void signOut();

  signals:
    void changed();

  private:
    std::optional<accounts::Actor> actor_;
};

}  // namespace exo::ui
