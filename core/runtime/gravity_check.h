#pragma once
// The direction check that sees the transmission's sign (issue 26): at the home posture, which
// the homing made known, with no patient attached and the other joint on its brake, the joint
// let go with zero torque for a moment: gravity moves it the way the device's model says, and
// the master must see it move that way. A transmission whose direction is reversed (a motor
// mounted the other way round than drives.yaml says) shows the fall mirrored. The motor and
// its encoder turn together, so no torque the master commands can tell this (DirectionProbe
// sees the other fault, a current that turns the motor against its encoder); gravity can.
#include "core/runtime/device_loop.h"

namespace exo {

struct GravityCheckSettings {
    double duration = 0.05;    // s with the brake released and no torque
    double min_motion = 2e-4;  // rad: less is "no motion" (friction held it)
};

class GravityCheck final : public DeviceProcedure {
  public:
    // expected_sign: the sign of the joint's acceleration the model predicts there (+1, -1).
    GravityCheck(int joint, int expected_sign, const GravityCheckSettings& settings) noexcept;

    bool step(const HardwareReading& reading, double t, Vec2& torque) noexcept override;

    // After it ran: +1 the joint fell the way the model says, -1 mirrored, 0 did not move.
    int agreement() const noexcept;
    double motion() const noexcept { return motion_; }

  private:
    int joint_;
    int expected_;
    GravityCheckSettings settings_;
    bool released_ = false;
    double released_at_ = 0.0;
    double start_q_ = 0.0;
    double motion_ = 0.0;
};

}  // namespace exo
