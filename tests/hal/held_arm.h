#pragma once
// For the master's tests that cycle for a while: the arm held where it is, as a session's hold
// does (core/runtime/arm_hold.h on the s2 model: gravity by the model, a PID for the rest). The
// emulated plant has gravity, mechanical stops and limit switches, so an arm left to a constant
// small torque falls onto a switch within a second and the drive faults (EMCY 0xFF06/0xFF07).
#include <memory>

#include "core/hardware/exo_hardware.h"
#include "core/model/plant_choice.h"
#include "core/runtime/arm_hold.h"

namespace exo::hal::test {

class HeldArm {
  public:
    explicit HeldArm(const Vec2& posture, const char* subject = "s2") : posture_(posture) {
        PlantChoice plant;
        plant.subject = parseSubject(subject);
        hold_ = armHoldFor(plant, HoldSettings{});
    }
    // The torque that holds the arm on its posture, from this cycle's reading.
    Vec2 torque(const HardwareReading& r, double dt) {
        DesiredState d;
        d.q = posture_;
        return hold_->torque(r.q, r.dq, d, dt);
    }
    const Vec2& posture() const noexcept { return posture_; }

  private:
    Vec2 posture_;
    std::unique_ptr<ArmHold> hold_;
};

}  // namespace exo::hal::test
