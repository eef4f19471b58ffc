#pragma once
// Fixed-size types for the 2-DOF exoskeleton (shoulder, elbow). Fixed sizes keep
// every real-time computation on the stack: no heap allocation in a control step.
#include <Eigen/Core>

namespace exo {

inline constexpr int kJoints = 2;

using Vec2 = Eigen::Matrix<double, kJoints, 1>;
using Mat2 = Eigen::Matrix<double, kJoints, kJoints>;

inline constexpr const char* kJointNames[kJoints] = {"shoulder", "elbow"};

}  // namespace exo
