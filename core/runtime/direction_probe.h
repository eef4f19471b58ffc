#pragma once
// The motor check of commissioning: with no patient attached and the other joint on its
// brake, a small torque each way on one joint (+T for one segment, -T for two, +T for one: no
// net push) and the sign of the motion it makes, as its encoder counts it. A motor whose leads
// are swapped turns against its encoder: every session would push the wrong way (positive
// feedback). The transmission's own direction is checked against gravity (gravity_check.h). The
// response is the correlation of the torque with the velocity's change, sum(tau_k (dq_{k+1} -
// dq_k)) / sum(tau_k^2 dt): about one over the joint's inertia when the transmission's direction is
// right, as much below zero when it is reversed (positive feedback in every session), near zero
// when nothing moved. Gravity and friction push the same way in every segment and cancel out of the
// sum.
#include "core/runtime/device_loop.h"

namespace exo {

struct DirectionProbeSettings {
    Vec2 torque = Vec2(3.0, 1.5);  // N m on the joint probed
    double segment = 0.03;         // s
    double min_response = 0.5;     // 1/(kg m^2): less is "no motion"
};

class DirectionProbe final : public DeviceProcedure {
  public:
    DirectionProbe(int joint, const DirectionProbeSettings& settings, double period) noexcept;

    bool step(const HardwareReading& reading, double t, Vec2& torque) noexcept override;
    const char* failure() const noexcept override;

    // After it ran: +1 the joint moved the way its torque pushed, -1 the other way, 0 nothing.
    int measuredSign() const noexcept;
    double response() const noexcept;

  private:
    int joint_;
    DirectionProbeSettings settings_;
    double period_;
    bool probing_ = false;
    double started_ = 0.0;
    double last_torque_ = 0.0;
    double last_dq_ = 0.0;
    double correlation_ = 0.0;
    double energy_ = 0.0;
    bool done_ = false;
};

}  // namespace exo
