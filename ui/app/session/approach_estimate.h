#pragma once
// How long the move from the exercise's rest posture to its state at t = 0 will take
// before the exercise itself: what the idle state bar announces.
#include "services/session/run_request.h"

namespace exo::ui {

// Seconds (0 when the approach is off), for the run's exercise and session parameters.
double approachSeconds(const services::ResolvedRun& run);

}  // namespace exo::ui
