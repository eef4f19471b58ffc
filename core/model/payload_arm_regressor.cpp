#include "core/model/payload_arm_regressor.h"

namespace exo {

void PayloadArmRegressor::regressor(const Vec2& q, const Vec2& x, const Vec2& y, const Vec2& z,
                                    Regressor& Y) const noexcept {
    Y.resize(kJoints, 1);
    Y.col(0) = kPayloadArmPerKg.inertia(q[1]) * z + kPayloadArmPerKg.coriolis(q[1], x) * y;
}

Vec2 PayloadArmRegressor::known(const Vec2& q, const Vec2& x, const Vec2& y,
                                const Vec2& z) const noexcept {
    return kPayloadArmKnown.inertia(q[1]) * z + kPayloadArmKnown.coriolis(q[1], x) * y;
}

Mat2 PayloadArmRegressor::inertia(const Vec2& q, const ParamVector& theta) const noexcept {
    return kPayloadArmKnown.inertia(q[1]) + theta[0] * kPayloadArmPerKg.inertia(q[1]);
}

Mat2 PayloadArmRegressor::coriolis(const Vec2& q, const Vec2& x,
                                   const ParamVector& theta) const noexcept {
    return kPayloadArmKnown.coriolis(q[1], x) + theta[0] * kPayloadArmPerKg.coriolis(q[1], x);
}

}  // namespace exo
