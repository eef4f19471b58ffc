#pragma once
// The interface every joint-torque controller implements (NN-ITSM of seed 000, the
// seed-001 controllers, baselines). One sign convention at the interface: the
// controller gets measured and desired states and returns the joint torque.
// step() runs on the real-time thread: noexcept, no allocation, no locks, no I/O.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/exercise/exercise.h"
#include "core/math/types.h"

namespace exo {

struct ControlInput {
    double t = 0.0;          // s since the start of the session
    Vec2 q = Vec2::Zero();   // measured joint angles, rad
    Vec2 dq = Vec2::Zero();  // measured joint velocities, rad/s
    DesiredState desired;
};

struct ControlOutput {
    Vec2 u = Vec2::Zero();         // commanded torque = u_model + u_robust, N m
    Vec2 u_model = Vec2::Zero();   // model-based part (NN-ITSM: u_NN)
    Vec2 u_robust = Vec2::Zero();  // robust / feedback part (NN-ITSM: u_SM)
    double s_norm = 0.0;           // norm of the sliding / filtered error variable
    double w_norm = 0.0;           // norm of the learned weights (0 where none)
};

class Controller {
  public:
    virtual ~Controller() = default;

    // Identifies the controller in configs, learned-state blobs and logs ("nn-itsm").
    virtual std::string_view kind() const noexcept = 0;
    // Starts a new run: integrators and first-step memory are cleared, learned state kept.
    virtual void reset() noexcept = 0;
    virtual ControlOutput step(const ControlInput& in) noexcept = 0;

    // The adaptive estimates logged each step (NN-ITSM: theta_hat) and their CSV prefix.
    virtual std::span<const double> parameters() const noexcept = 0;
    virtual std::string_view parameterLabel() const noexcept = 0;

    // What a subject's next session may start from. Not real-time: these allocate and
    // loadLearnedState throws std::runtime_error when the blob does not fit.
    virtual std::vector<std::uint8_t> saveLearnedState() const = 0;
    virtual void loadLearnedState(std::span<const std::uint8_t> blob) = 0;
    virtual void clearLearnedState() noexcept = 0;
};

}  // namespace exo
