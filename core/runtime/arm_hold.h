#pragma once
// The hold that carries the arm from the first cycle after enable, whatever the controller and
// its weights: the device's and the subject's model (ArmDynamics: Winter's tables from the
// subject's mass and height) as a computed torque along the posture to hold (the measured one
// at enable, then the session's desired trajectory) with a PID for what the model gets wrong.
// It lives outside every controller, so the paper's equations stay as they are; the session
// blends it into the controller's torque and hands the arm over (HoldTransfer).
// torque() runs on the real-time thread: noexcept, no allocation.
#include <array>
#include <memory>

#include "core/exercise/exercise.h"
#include "core/math/types.h"
#include "core/model/plant_dynamics.h"

namespace exo {

struct HoldSettings {
    bool enabled = true;                // `session.hold`; off: the controller alone from enable
    Vec2 kp = Vec2(80.0, 50.0);         // N m/rad
    Vec2 kd = Vec2(10.0, 4.0);          // N m s/rad
    Vec2 ki = Vec2(160.0, 100.0);       // N m/(rad s): a model's error in mass, held out in ~0.5 s
    double integral_limit = 8.0;        // N m: the most the integral may add
    double release_time = 3.0;          // s: the fastest the controller takes over (HoldTransfer)
    double error_ok = 0.5 * 0.0174533;  // rad: below it the controller may take over

    void validate() const;
};

class ArmHold {
  public:
    // `model`: the model the session believes (the device with the subject on it).
    ArmHold(std::shared_ptr<const PlantDynamics> model, const HoldSettings& settings);

    // The torque that holds the arm on `desired` this cycle; the integral advances by dt.
    Vec2 torque(const Vec2& q, const Vec2& dq, const DesiredState& desired, double dt) noexcept;
    void reset() noexcept { integral_.setZero(); }

  private:
    std::shared_ptr<const PlantDynamics> model_;
    HoldSettings settings_;
    Vec2 integral_ = Vec2::Zero();  // N m
};

struct PlantChoice;
// The hold a session on `plant` believes in: the exoskeleton with the subject's segments from
// the tables and relaxed joints, without the simulated subject's own impedance or true segment
// masses (a session cannot know them beforehand). None for the payload arm (no gravity in its
// plane) or when `settings` has the hold off.
std::unique_ptr<ArmHold> armHoldFor(const PlantChoice& plant, const HoldSettings& settings);

// The bumpless hand-over from the hold to the controller, joint by joint:
//   u = u_ctrl + share .* hold.
// At the hand-over each joint's share is what the controller's first torque lacks of the
// hold's, 1 - (u_ctrl . hold) / hold^2 clamped to [0, 1]: a cold NN-ITSM (u_ctrl = 0) gets the
// whole hold added, a controller that already carries the arm (warm weights, a gravity model)
// none, and one that knows only the device part of it. From then on each share falls no faster
// than 1 / release_time per second, and only while its joint tracks: the rate is
// max(0, 1 - |q_d - q| / error_ok) / release_time: it falls at full speed on a perfect track
// and stands still from error_ok on, never climbing back (a hold added to a controller that
// overshoots would only push further). Once at 0 a joint stays there. The controller always
// has the whole of its own authority, so it learns in its own closed loop, from the errors
// the falling share leaves it; and the hold's part of u_cmd is u_cmd - (u_model + u_robust),
// which the log keeps exactly.
class HoldTransfer {
  public:
    explicit HoldTransfer(const HoldSettings& settings) : settings_(settings) {}

    // At the hand-over, from the controller's first torque and the hold's.
    void begin(const Vec2& controller, const Vec2& hold) noexcept;
    // The shares for this cycle; then they advance by dt on this cycle's errors.
    const Vec2& share() const noexcept { return share_; }
    bool released() const noexcept { return share_.maxCoeff() <= 0.0; }
    void advance(const Vec2& abs_error, double dt) noexcept;

  private:
    HoldSettings settings_;
    Vec2 share_ = Vec2::Ones();
    std::array<bool, kJoints> done_{};
};

}  // namespace exo
