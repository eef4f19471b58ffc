#pragma once
// Checked every cycle, before the torque reaches the motors. The first failing check
// trips: the session loop then puts the hardware in the safe state in the same cycle.
#include <optional>

#include "core/hardware/exo_hardware.h"
#include "core/runtime/session_params.h"
#include "core/runtime/session_types.h"

namespace exo {

struct CycleSignals {
    double t = 0.0;
    Vec2 q = Vec2::Zero();
    Vec2 dq = Vec2::Zero();
    Vec2 q_des = Vec2::Zero();
    Vec2 u_cmd = Vec2::Zero();
    bool hardware_fault = false;
    const HardwareFault* fault = nullptr;
    double heartbeat_age = 0.0;  // s since the non-RT side last checked in
};

class SafetySupervisor {
  public:
    SafetySupervisor(const SafetyLimits& limits, const Vec2& torque_limits) noexcept;

    // The trip event, or nothing when every check passes. Counts saturated cycles.
    std::optional<SessionEvent> check(const CycleSignals& s) noexcept;

    long saturatedCycles() const noexcept { return saturated_total_; }
    bool saturatedNow() const noexcept { return saturated_run_ > 0; }

  private:
    SafetyLimits limits_;
    Vec2 torque_limits_;
    long saturated_run_ = 0;
    long saturated_total_ = 0;
};

// Fills an event without allocating (snprintf into its fixed buffer).
SessionEvent makeEvent(double t, EventCode code, int joint, double value, double limit,
                       const char* format, ...) noexcept __attribute__((format(printf, 6, 7)));

}  // namespace exo
