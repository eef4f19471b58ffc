#include "core/sim/sensor_model.h"

#include <cmath>
#include <numbers>

namespace exo {

SensorModel::SensorModel(const PlantParams& plant, double dt, std::uint64_t seed)
    : dt_(dt), noise_sigma_(plant.sensor.velocity_noise_sigma), rng_(seed) {
    for (int j = 0; j < kJoints; ++j) {
        const double counts_per_joint_rev =
            plant.sensor.encoder_counts_per_motor_rev * plant.actuators[j].gear_ratio;
        resolution_[j] = 2.0 * std::numbers::pi / counts_per_joint_rev;
    }
    const double tau = 1.0 / (2.0 * std::numbers::pi * plant.sensor.velocity_filter_cutoff_hz);
    filter_gain_ = dt / (tau + dt);
}

SensorModel::SensorModel(double dt, std::uint64_t seed, double velocity_noise_sigma)
    : resolution_(Vec2::Zero()),
      dt_(dt),
      filter_gain_(1.0),
      noise_sigma_(velocity_noise_sigma),
      ideal_(true),
      rng_(seed) {}

SensorModel SensorModel::ideal(double velocity_noise_sigma, double dt, std::uint64_t seed) {
    return SensorModel(dt, seed, velocity_noise_sigma);
}

double SensorModel::quantize(double q, int joint) const noexcept {
    if (ideal_) return q;
    return std::round(q / resolution_[joint]) * resolution_[joint];
}

void SensorModel::reset(const Vec2& q, const Vec2& dq) noexcept {
    for (int j = 0; j < kJoints; ++j) last_q_[j] = quantize(q[j], j);
    filtered_dq_ = dq;
}

Measurement SensorModel::sample(const Vec2& q_true, const Vec2& dq_true) noexcept {
    if (!ideal_) return sample(q_true);
    Measurement m{q_true, dq_true};
    if (noise_sigma_ > 0.0) {
        for (int j = 0; j < kJoints; ++j) m.dq[j] += noise_sigma_ * normal_(rng_);
    }
    return m;
}

Measurement SensorModel::sample(const Vec2& q_true) noexcept {
    Measurement m;
    for (int j = 0; j < kJoints; ++j) m.q[j] = quantize(q_true[j], j);
    const Vec2 raw_dq = (m.q - last_q_) / dt_;
    filtered_dq_ += filter_gain_ * (raw_dq - filtered_dq_);
    last_q_ = m.q;
    m.dq = filtered_dq_;
    if (noise_sigma_ > 0.0) {
        for (int j = 0; j < kJoints; ++j) m.dq[j] += noise_sigma_ * normal_(rng_);
    }
    return m;
}

}  // namespace exo
