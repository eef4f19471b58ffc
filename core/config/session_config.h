#pragma once
// The "session" and "safety" sections of a config file into SessionParams:
//   session: {period (read into RunConfig::period and passed in here), pause_ramp_time,
//             return_speed, rest_hold_time, approach (on|off), approach_speed,
//             approach_min_time, hold (on|off), hold_kp, hold_kd, hold_ki,
//             hold_integral_limit, hold_release_time,
//             hold_error_ok, realtime_priority, telemetry_capacity, event_capacity}
//   safety:  {position_margin, velocity_limit: [.., ..], tracking_error_limit,
//             saturation_cycles_limit, stall_warning, max_control_gap, max_missed_share,
//             watchdog_timeout}
// A config that still has safety.max_consecutive_overruns is refused, naming its successor.
// The range of motion comes from the plant's joint limits (or the subject's record).
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/runtime/session_params.h"

namespace exo {

void applySessionConfig(const YAML::Node& root, const std::string& source, SessionParams& params);
// Defaults, then the file's sections when path is not empty. `period`: RunConfig::period.
SessionParams loadSessionParams(const std::string& path, double period,
                                const std::array<JointLimits, kJoints>& range_of_motion);

}  // namespace exo
