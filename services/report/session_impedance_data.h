#pragma once
// What the session report's assessment page shows (issue 21): the fit of the session's log,
// per joint the measured arm torque (the drives' torque less the exoskeleton's own model)
// and the torque of the fitted model over the samples the fit used. Filled by
// services/impedance (which runs the estimator); drawn by ui/report.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/math/types.h"
#include "db/impedance_repository.h"
#include "services/report/sample.h"

namespace exo::report {

struct SessionImpedanceData {
    std::optional<db::StoredImpedance> fit;  // none when the estimate could not be made
    std::string error;                       // why not (English), when none
    std::array<std::vector<Sample>, kJoints> measured{};  // {t, N m}
    std::array<std::vector<Sample>, kJoints> fitted{};
};

}  // namespace exo::report
