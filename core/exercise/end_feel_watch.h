#pragma once
// The joint's passive torque during the passive stretch assessment, as a clinician feels the
// end of a stretch: the drives' measured torque less the rigid arm (the exoskeleton's links
// and rotors, the limb's segments from the subject's body figures: gravity, inertia, Coriolis)
// and the gearbox friction, the terms the impedance estimate also takes off or fits (about
// 15 N m of gravity at a horizontal shoulder). What is left is the tissue's resistance: its
// spring, damper and reflex. A stretch ends where that resistance reaches the joint's end-feel
// torque, or where the drive's own torque nears its limit, whichever comes first.
// Real-time: observe() and check() are noexcept and allocate nothing.
#include <optional>

#include "core/math/types.h"
#include "core/model/arm_dynamics.h"
#include "core/model/plant_params.h"

namespace exo {

// Why a stretch of the assessment ended (stored: never renumber).
enum class StretchEnd : int {
    Plan = 0,        // where the protocol planned it: the edge of the allowed range
    EndFeel = 1,     // the joint's passive torque reached the end-feel torque
    DriveLimit = 2,  // the drive's torque came near its limit first
};

struct EndFeelLimits {
    Vec2 end_feel_torque = Vec2(10.0, 8.0);  // N m per joint (assessment.end_feel_torque)
    Vec2 drive_limit = Vec2::Zero();         // N m, the drives' torque limits
    // The share of the drive's limit at which a stretch ends: the supervisor trips at the
    // limit itself, and the fast stretch still needs its deceleration.
    double drive_share = 0.85;
};

class EndFeelWatch {
  public:
    // `rigid`: rigidArm() of the plant and subject; `period`: the control period.
    EndFeelWatch(const ArmDynamics& rigid, const EndFeelLimits& limits, double period);

    // The arm without the subject's joints (their springs, dampers and reflex), for the
    // watch and for the estimate's reading of where a stretch ended.
    static ArmDynamics rigidArm(const PlantParams& plant, const SubjectSpec& subject);
    // The tissue's resistance, N m per joint, positive toward larger angles (the torque the
    // drive gives beyond the rigid arm).
    static Vec2 resistance(const ArmDynamics& rigid, const Vec2& q, const Vec2& dq, const Vec2& ddq,
                           const Vec2& torque) noexcept;

    // Each control cycle: the reading and the desired acceleration (the arm follows it).
    void observe(const Vec2& q, const Vec2& dq, const Vec2& ddq_desired,
                 const Vec2& torque) noexcept;
    // Whether a stretch of `joint` toward `direction` (+1: larger angles) must end now.
    std::optional<StretchEnd> check(int joint, double direction) const noexcept;
    Vec2 resistance() const noexcept { return filtered_; }  // low-pass filtered
    const EndFeelLimits& limits() const noexcept { return limits_; }

  private:
    ArmDynamics rigid_;
    EndFeelLimits limits_;
    double alpha_;  // of the first-order low-pass (20 ms: a spike is not an end-feel)
    Vec2 filtered_ = Vec2::Zero();
    Vec2 torque_ = Vec2::Zero();
    bool primed_ = false;
};

}  // namespace exo
