#include "ui/app/approach_estimate.h"

#include <exception>

#include "core/config/session_config.h"
#include "core/runtime/approach.h"

namespace exo::ui {

double approachSeconds(const services::ResolvedRun& run) {
    // The runtime's own settings (session.approach, approach_speed, approach_min_time);
    // a config that cannot be read is reported when Start is pressed: estimate with the
    // defaults meanwhile.
    ApproachSettings settings;
    try {
        settings =
            loadSessionParams(run.config_path, run.config.period, run.range_of_motion).approach;
    } catch (const std::exception&) {
    }
    if (run.approach) settings.enabled = *run.approach;
    return approachDuration(startPosition(run.exercise), desiredAt(run.exercise, 0.0), settings,
                            run.config.period);
}

}  // namespace exo::ui
