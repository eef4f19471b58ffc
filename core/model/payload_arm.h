#pragma once
// The horizontal 2-link arm of seed 001 (Berghuis, Ortega, Nijmeijer 1993), Appendix II:
//   M(q) = M0(q) + m_p Mp(q),  C(q, dq) = C0(q, dq) + m_p Cp(q, dq),  no gravity,
//   Mp = [2 + 2 cos q2, 1 + cos q2; 1 + cos q2, 1]   (l1 = l2 = 1 m; the printed M21
//   "1 cos(q2)" is read as 1 + cos q2, which symmetry requires)
//   M0 = [8.77 + 1.02 c2, 0.76 + 0.51 c2; 0.76 + 0.51 c2, 0.62], C0 from 0.51 sin q2.
// Both parts are of the form [a + 2b c2, d + b c2; d + b c2, e], so C follows from the
// Christoffel symbols with h = b sin q2.
#include "core/model/plant_dynamics.h"

namespace exo {

struct PayloadArmParams {
    double payload = 2.0;  // kg, m_p (the paper's simulation study)
    // The paper gives no actuator limits: large enough never to act in its study.
    double torque_limit = 1000.0;  // N m, each joint

    // Throws std::invalid_argument naming the bad value.
    void validate() const;
    bool operator==(const PayloadArmParams&) const = default;
};

// The coefficients (a, b, d, e) of one [a + 2b c2, d + b c2; d + b c2, e] inertia part.
struct TwoLinkInertia {
    double a = 0.0, b = 0.0, d = 0.0, e = 0.0;

    Mat2 inertia(double q2) const noexcept;
    Mat2 coriolis(double q2, const Vec2& dq) const noexcept;
};

inline constexpr TwoLinkInertia kPayloadArmKnown{8.77, 0.51, 0.76, 0.62};  // (44)
inline constexpr TwoLinkInertia kPayloadArmPerKg{2.0, 1.0, 1.0, 1.0};      // (42), per kg

class PayloadArmDynamics final : public PlantDynamics {
  public:
    explicit PayloadArmDynamics(double payload) : payload_(payload) {}

    Mat2 inertia(const Vec2& q) const noexcept override;
    Mat2 coriolis(const Vec2& q, const Vec2& dq) const noexcept override;
    Vec2 potentialTorque(const Vec2&) const noexcept override { return Vec2::Zero(); }
    Vec2 dissipation(const Vec2&) const noexcept override { return Vec2::Zero(); }
    Vec2 acceleration(const Vec2& q, const Vec2& dq, const Vec2& tau) const noexcept override;
    double potentialEnergy(const Vec2&) const noexcept override { return 0.0; }

    double payload() const noexcept { return payload_; }

  private:
    double payload_;
};

}  // namespace exo
