#include "core/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace exo {

Simulator::Simulator(const PlantParams& plant, const SubjectSpec& subject, double dt,
                     std::uint64_t seed)
    : dynamics_(std::make_shared<const ArmDynamics>(plant, subject)),
      sensor_(plant, dt, seed),
      disturbance_(plant.disturbance),
      torque_limits_(plant.torqueLimits()),
      dt_(dt),
      substeps_(plant.substeps),
      stops_(plant.stops) {}

namespace {

SensorModel sensorFor(const PlantChoice& plant, double dt, std::uint64_t seed) {
    if (plant.kind == PlantKind::PayloadArm) {
        return SensorModel::ideal(plant.params.sensor.velocity_noise_sigma, dt, seed);
    }
    return SensorModel(plant.params, dt, seed);
}

Vec2 torqueLimitsFor(const PlantChoice& plant) {
    if (plant.kind == PlantKind::PayloadArm) {
        return Vec2::Constant(plant.payload_arm.torque_limit);
    }
    return plant.params.torqueLimits();
}

}  // namespace

Simulator::Simulator(const PlantChoice& plant, double dt, std::uint64_t seed)
    : dynamics_(makeDynamics(plant)),
      sensor_(sensorFor(plant, dt, seed)),
      disturbance_(plant.params.disturbance),
      torque_limits_(torqueLimitsFor(plant)),
      dt_(dt),
      substeps_(plant.params.substeps) {
    // The stops are the exoskeleton's; the payload arm has none.
    if (plant.kind == PlantKind::Exo) stops_ = plant.params.stops;
}

void Simulator::reset(const Vec2& q0, const Vec2& dq0) noexcept {
    q_ = q0;
    dq_ = dq0;
    time_ = 0.0;
    braked_ = {};
    sensor_.reset(q0, dq0);
}

void Simulator::setSubject(const PlantParams& plant, const SubjectSpec& subject) {
    dynamics_ = std::make_shared<const ArmDynamics>(plant, subject);
}

Measurement Simulator::measure() noexcept { return sensor_.sample(q_, dq_); }

void Simulator::setBrake(bool engaged) noexcept {
    for (int j = 0; j < kJoints; ++j) setBrake(j, engaged);
}

void Simulator::setBrake(int joint, bool engaged) noexcept {
    braked_[joint] = engaged;
    if (engaged) dq_[joint] = 0.0;
}

// One-sided: the spring and its damper push the joint back out of the stop, never pull
// it in. Exactly zero away from the stops (the trajectories there are unchanged).
Vec2 Simulator::stopTorque(const Vec2& q, const Vec2& dq) const noexcept {
    Vec2 tau = Vec2::Zero();
    for (int j = 0; j < kJoints; ++j) {
        const MechanicalStop& s = stops_[j];
        if (s.stiffness <= 0.0) continue;
        if (q[j] < s.position_min) {
            tau[j] = std::max(0.0, s.stiffness * (s.position_min - q[j]) - s.damping * dq[j]);
        } else if (q[j] > s.position_max) {
            tau[j] = std::min(0.0, -s.stiffness * (q[j] - s.position_max) - s.damping * dq[j]);
        }
    }
    return tau;
}

// With one joint braked the brake takes whatever torque holds it: the free joint moves
// with the braked one's acceleration zero, (M a)_f / M_ff from the unconstrained a.
Vec2 Simulator::acceleration(const Vec2& q, const Vec2& dq, const Vec2& tau) const noexcept {
    Vec2 a = dynamics_->acceleration(q, dq, tau + stopTorque(q, dq));
    if (!braked_[0] && !braked_[1]) return a;
    const Mat2 m = dynamics_->inertia(q);
    for (int f = 0; f < kJoints; ++f) {
        if (braked_[f]) continue;
        a[f] = (m.row(f) * a)(0) / m(f, f);
    }
    for (int j = 0; j < kJoints; ++j) {
        if (braked_[j]) a[j] = 0.0;
    }
    return a;
}

Vec2 Simulator::disturbance(double t) const noexcept {
    if (t < disturbance_.start_time) return Vec2::Zero();
    const double phase =
        2.0 * std::numbers::pi * disturbance_.frequency_hz * (t - disturbance_.start_time);
    return disturbance_.offset + disturbance_.amplitude * std::sin(phase);
}

Vec2 Simulator::step(const Vec2& u_command) noexcept {
    Vec2 u;
    for (int j = 0; j < kJoints; ++j) {
        // A non-finite command never reaches the motors.
        const double command = std::isfinite(u_command[j]) ? u_command[j] : 0.0;
        u[j] = std::clamp(command, -torque_limits_[j], torque_limits_[j]);
    }
    if (braked_[0] && braked_[1]) {
        time_ += dt_;
        return Vec2::Zero();
    }
    const Vec2 tau = u + disturbance(time_);  // disturbance sampled with the same hold
    const double h = dt_ / substeps_;
    for (int i = 0; i < substeps_; ++i) {
        const Vec2 k1q = dq_;
        const Vec2 k1v = acceleration(q_, dq_, tau);
        const Vec2 k2q = dq_ + 0.5 * h * k1v;
        const Vec2 k2v = acceleration(q_ + 0.5 * h * k1q, k2q, tau);
        const Vec2 k3q = dq_ + 0.5 * h * k2v;
        const Vec2 k3v = acceleration(q_ + 0.5 * h * k2q, k3q, tau);
        const Vec2 k4q = dq_ + h * k3v;
        const Vec2 k4v = acceleration(q_ + h * k3q, k4q, tau);
        q_ += (h / 6.0) * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
        dq_ += (h / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    for (int j = 0; j < kJoints; ++j) {
        if (braked_[j]) dq_[j] = 0.0;  // held exactly, however the sub-steps rounded
    }
    time_ += dt_;
    return u;
}

}  // namespace exo
