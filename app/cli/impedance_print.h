#pragma once
// The joint impedance as the CLI prints it, one formatter for `session run`, `session assess`,
// `session estimate` and `assess`: per joint the figures with their 95 % intervals, the fit's
// R², samples, catch angle and the single-speed-band caveat, or why the joint was not fitted.
#include "db/impedance_repository.h"
#include "services/session/session_service.h"

namespace exo::cli {

// "  shoulder: stiffness 3.000 [2.990, 3.010] N m/rad (...), ...; R2 0.999, 42000 samples"
void printImpedance(const db::StoredImpedance& impedance);

// What a recorded session's end stored: "  joint impedance (95 % intervals), stored with the
// session:" and printImpedance, or "  joint impedance not estimated: <why>".
void printSessionImpedance(const services::RecordedReport& report);

}  // namespace exo::cli
