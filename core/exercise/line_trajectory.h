#pragma once
// Seed 001, section IV: the tip of the payload arm (l1 = l2 = 1 m, origin at joint 1)
// moves along a straight line from (-1.25, 1.25) m to (1.25, 1.25) m in 1.5 s, then
// holds. The paper gives no time law: a quintic (zero velocity and acceleration at both
// ends). Joint angles by inverse kinematics with the elbow at q2 > 0; velocities and
// accelerations through the Jacobian: dq = J^-1 dp, ddq = J^-1 (ddp - dJ dq).
#include "core/exercise/trajectory.h"

namespace exo {

struct LineSpec {
    Vec2 from = Vec2(-1.25, 1.25);  // m
    Vec2 to = Vec2(1.25, 1.25);     // m
    double move_time = 1.5;         // s
};

class LineTrajectory final : public Trajectory {
  public:
    // Throws std::invalid_argument when a point of the line is out of reach.
    explicit LineTrajectory(const LineSpec& spec = {});

    DesiredState at(double t) const noexcept override;
    Vec2 start() const noexcept override { return at(0.0).q; }

    // Tip position of the arm at joint angles q.
    static Vec2 tip(const Vec2& q) noexcept;

  private:
    LineSpec spec_;
};

}  // namespace exo
