#pragma once
// What every page shares: the open database (whose path the session run's recorder and
// the reports open on their own threads), the database worker through which the pages
// read and write, the undo stack of their edits, who is logged in, and the device's joint
// limits (the limits every subject's range of motion and every exercise must fit in), and
// the emulated bench.
#include <array>
#include <memory>

#include "core/model/plant_params.h"
#include "db/database.h"
#include "services/accounts/password_hash.h"
#include "services/device/emulated_bench.h"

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
    // The emulated CAN bench, powered as long as the application runs: homed once on the
    // Device page, then every Emulated CAN session on it.
    std::shared_ptr<services::EmulatedBench> bench = std::make_shared<services::EmulatedBench>();
};

}  // namespace exo::ui
