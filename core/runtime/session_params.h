#pragma once
// Parameters of a session run: pacing, transitions, ring sizes, safety limits.
// YAML section "session" and "safety" (core/config/session_config.*).
#include <array>
#include <cstddef>

#include "core/math/types.h"
#include "core/model/plant_params.h"

namespace exo {

struct SafetyLimits {
    // The subject's range of motion allowed by the therapist (default: the plant's).
    std::array<JointLimits, kJoints> range_of_motion{};
    double position_margin = 0.1;          // rad beyond the range of motion
    Vec2 velocity_limit = Vec2(2.5, 2.5);  // rad/s
    double tracking_error_limit = 0.6;     // rad, |q_d - q| on any joint
    long saturation_cycles_limit = 1000;   // consecutive cycles at the torque limit
    int max_consecutive_overruns = 10;
    double watchdog_timeout = 0.5;  // s without a heartbeat from the non-RT side
    bool watchdog_enabled = false;  // on for paced (real-time) sessions

    void validate() const;
};

struct SessionParams {
    double period = 0.001;  // s: the control period, `session.period`; every part
                            // (controller, plant, drives, metrics) takes it from here
    bool realtime = false;  // paced by the wall clock
    // Free-running only: the loop waits for the consumers instead of dropping samples, so
    // a simulation records every cycle. Never with `realtime`.
    bool wait_for_consumers = false;
    // Paced: sleep until this long before each deadline, then spin (0: sleep all the way).
    double wake_spin_us = 0.0;
    int realtime_priority = 80;    // SCHED_FIFO priority when permitted
    double pause_ramp_time = 1.5;  // s to slow to a hold or speed back up
    double return_speed = 0.3;     // rad/s peak speed of the return to rest
    double rest_hold_time = 0.5;   // s held at rest before completing
    std::size_t telemetry_capacity = std::size_t{1} << 16;  // samples (65 s at 1 kHz)
    std::size_t event_capacity = 1024;
    SafetyLimits safety;

    void validate() const;
};

}  // namespace exo
