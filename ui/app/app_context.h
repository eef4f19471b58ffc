#pragma once
// What every page shares: the open database (whose path the session run's recorder and
// the reports open on their own threads), the database worker through which the pages
// read and write, the undo stack of their edits, who is logged in, and the device's joint
// limits (the limits every subject's range of motion and every exercise must fit in).
#include <array>

#include "core/model/plant_params.h"
#include "db/database.h"
#include "services/accounts/password_hash.h"

class QUndoStack;

namespace exo::ui {

class CurrentUser;
class DatabaseWorker;

struct AppContext {
    db::Database& database;
    DatabaseWorker& worker;
    QUndoStack& undo;
    CurrentUser& user;  // who is logged in: their Actor goes with every request
    std::array<JointLimits, kJoints> device_limits = PlantParams{}.limits;
    // The Argon2id cost of the passwords set here (the tests' is libsodium's minimum).
    accounts::PasswordCost password_cost = accounts::kLoginCost;
};

}  // namespace exo::ui
