#include "ui/app/session/approach_estimate.h"

#include "core/runtime/approach.h"

namespace exo::ui {

double approachSeconds(const services::ResolvedRun& run) {
    // The runtime's own settings (session.approach, approach_speed, approach_min_time), from
    // the config as the run read it.
    ApproachSettings settings = run.config_file.session.approach;
    if (run.approach) settings.enabled = *run.approach;
    return approachDuration(startPosition(run.exercise), desiredAt(run.exercise, 0.0), settings,
                            run.config.period);
}

}  // namespace exo::ui
