#pragma once
// What every page shares: the open database (whose path the session run's recorder and
// the reports open on their own threads), the database worker through which the pages
// read and write, the undo stack of their edits, and the device's joint limits (the
// limits every subject's range of motion and every exercise must fit in).
#include <array>

#include "core/model/plant_params.h"
#include "db/database.h"

class QUndoStack;

namespace exo::ui {

class DatabaseWorker;

struct AppContext {
    db::Database& database;
    DatabaseWorker& worker;
    QUndoStack& undo;
    std::array<JointLimits, kJoints> device_limits = PlantParams{}.limits;
};

}  // namespace exo::ui
