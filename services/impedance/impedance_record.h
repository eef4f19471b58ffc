#pragma once
// The estimator's result (services/estimate) as the database keeps it (db/impedance_repository.h).
#include <cstdint>
#include <string>

#include "db/impedance_repository.h"
#include "services/impedance/impedance_estimate.h"

namespace exo::services {

// Stored with every fit: raise it when the estimator's method changes what it gives, so that
// a trend can tell fits of different methods apart.
inline constexpr int kImpedanceEstimatorVersion = 1;

db::StoredImpedance storedImpedance(std::int64_t session_id, const ImpedanceEstimate& estimate);
// Both joints not fitted: the estimate itself failed with `error` (EstimateFailed, its text
// "the estimate failed: <error>").
db::StoredImpedance notFittedImpedance(std::int64_t session_id, bool from_assessment,
                                       const std::string& error);

}  // namespace exo::services
