#pragma once
// The linear-in-parameters form of a plant (seed 001, (29)):
//   M(q) z + C(q, x) y + G(q) + D(y) = known(q, x, y, z) + Y(q, x, y, z) theta
// known() is the part the controller knows exactly (the payload arm's own links); D is
// friction evaluated at y, the velocity the controller feeds forward. Sizes are fixed at
// compile time (at most kMaxParameters), so no evaluation allocates.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/math/types.h"

namespace exo {

inline constexpr int kMaxParameters = 16;

using ParamVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxParameters, 1>;
using Regressor = Eigen::Matrix<double, kJoints, Eigen::Dynamic, 0, kJoints, kMaxParameters>;

class LinearModel {
  public:
    virtual ~LinearModel() = default;

    // Identifies the plant in learned-state blobs ("exo", "payload-arm").
    virtual const char* plantName() const noexcept = 0;
    virtual int parameterCount() const noexcept = 0;
    virtual std::vector<std::string> parameterNames() const = 0;

    virtual void regressor(const Vec2& q, const Vec2& x, const Vec2& y, const Vec2& z,
                           Regressor& Y) const noexcept = 0;
    virtual Vec2 known(const Vec2& q, const Vec2& x, const Vec2& y,
                       const Vec2& z) const noexcept = 0;

    // M(q) and C(q, x) for parameters theta: the bounds of the gain conditions.
    virtual Mat2 inertia(const Vec2& q, const ParamVector& theta) const noexcept = 0;
    virtual Mat2 coriolis(const Vec2& q, const Vec2& x,
                          const ParamVector& theta) const noexcept = 0;

    // known + Y theta: the model torque.
    Vec2 torque(const Vec2& q, const Vec2& x, const Vec2& y, const Vec2& z,
                const ParamVector& theta, Regressor& Y) const noexcept {
        regressor(q, x, y, z, Y);
        return known(q, x, y, z) + Y * theta;
    }
};

}  // namespace exo
