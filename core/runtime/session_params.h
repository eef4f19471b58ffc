#pragma once
// Parameters of a session run: pacing, transitions, ring sizes, safety limits.
// YAML section "session" and "safety" (core/config/session_config.*).
#include <array>
#include <cstddef>

#include "core/math/types.h"
#include "core/model/plant_params.h"
#include "core/runtime/approach.h"
#include "core/runtime/arm_hold.h"

namespace exo {

struct SafetyLimits {
    // The subject's range of motion allowed by the therapist (default: the plant's).
    std::array<JointLimits, kJoints> range_of_motion{};
    double position_margin = 0.1;          // rad beyond the range of motion
    Vec2 velocity_limit = Vec2(2.5, 2.5);  // rad/s
    double tracking_error_limit = 0.6;     // rad, |q_d - q| on any joint
    long saturation_cycles_limit = 1000;   // consecutive cycles at the torque limit
    // Timing, paced sessions only: the control gap is the wall time between two torque
    // commands written to the hardware. A gap over stall_warning is one warning event; over
    // max_control_gap the exercise ends with the smooth stop; a second such gap, or more
    // than max_missed_share of the deadlines of any 1 s missed, is the safe state.
    double stall_warning = 0.005;    // s
    double max_control_gap = 0.025;  // s; below the drives' heartbeat timeout (checked there)
    double max_missed_share = 0.2;   // of the deadlines in any 1 s window
    double watchdog_timeout = 0.5;   // s without a heartbeat from the non-RT side
    bool watchdog_enabled = false;   // on for paced (real-time) sessions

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
    ApproachSettings approach;     // from the measured posture to the exercise's start
    HoldSettings hold;             // the arm held from the first cycle, then handed over
    std::size_t telemetry_capacity = std::size_t{1} << 16;  // samples (65 s at 1 kHz)
    std::size_t event_capacity = 1024;
    SafetyLimits safety;

    void validate() const;
};

}  // namespace exo
