#pragma once
// What the controller sees of the plant: encoder-quantized joint angles and a
// velocity estimate by filtered differentiation, with optional Gaussian noise. The ideal
// sensor (the payload arm of seed 001) reads the true angles and velocities, plus noise.
#include <cstdint>
#include <random>

#include "core/math/types.h"
#include "core/model/plant_params.h"

namespace exo {

struct Measurement {
    Vec2 q = Vec2::Zero();
    Vec2 dq = Vec2::Zero();
};

class SensorModel {
  public:
    SensorModel(const PlantParams& plant, double dt, std::uint64_t seed);
    static SensorModel ideal(double velocity_noise_sigma, double dt, std::uint64_t seed);

    void reset(const Vec2& q, const Vec2& dq) noexcept;
    // Call once per control period with the plant's true joint angles.
    Measurement sample(const Vec2& q_true) noexcept;
    // The same, with the true velocity that only the ideal sensor uses.
    Measurement sample(const Vec2& q_true, const Vec2& dq_true) noexcept;
    double resolution(int joint) const noexcept { return resolution_[joint]; }

  private:
    SensorModel(double dt, std::uint64_t seed, double velocity_noise_sigma);
    double quantize(double q, int joint) const noexcept;

    Vec2 resolution_;  // rad per encoder count at the joint
    double dt_;
    double filter_gain_;  // first-order low-pass: v += a (v_raw - v)
    double noise_sigma_;
    bool ideal_ = false;
    Vec2 last_q_ = Vec2::Zero();
    Vec2 filtered_dq_ = Vec2::Zero();
    std::mt19937_64 rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace exo
