#pragma once
// The payload arm (seed 001, Appendix II) in linear-in-parameters form: the links are
// known, the payload is the one unknown, theta = (m_p):
//   known = M0(q) z + C0(q, x) y,   Y = Mp(q) z + Cp(q, x) y.
#include "core/model/linear_model.h"
#include "core/model/payload_arm.h"

namespace exo {

class PayloadArmRegressor final : public LinearModel {
  public:
    const char* plantName() const noexcept override { return "payload-arm"; }
    int parameterCount() const noexcept override { return 1; }
    std::vector<std::string> parameterNames() const override { return {"payload"}; }

    void regressor(const Vec2& q, const Vec2& x, const Vec2& y, const Vec2& z,
                   Regressor& Y) const noexcept override;
    Vec2 known(const Vec2& q, const Vec2& x, const Vec2& y, const Vec2& z) const noexcept override;
    Mat2 inertia(const Vec2& q, const ParamVector& theta) const noexcept override;
    Mat2 coriolis(const Vec2& q, const Vec2& x, const ParamVector& theta) const noexcept override;
};

}  // namespace exo
