#pragma once
// What every page shares: the open database and the device's joint limits (the
// limits every subject's range of motion and every exercise must fit in).
#include <array>

#include "core/model/plant_params.h"
#include "db/database.h"

namespace exo::ui {

struct AppContext {
    db::Database& database;
    std::array<JointLimits, kJoints> device_limits = PlantParams{}.limits;
};

}  // namespace exo::ui
