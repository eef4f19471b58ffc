#pragma once
// Parameters of the seed-001 controllers (Berghuis, Ortega, Nijmeijer 1993; DESIGN.md
// section 4). Defaults are the paper's simulation study (section IV); the gains for the
// exoskeleton are in resources/config/*-exo.yaml. Gains are diagonal: Kp = diag(kp).
#include <string>

#include "core/math/types.h"

namespace exo {

// Where the adaptive estimate theta_hat starts, or which model a fixed-model law uses:
// zero; the device without its load (exo: no subject, payload arm: no payload); or the
// plant as simulated.
enum class ModelEstimate { Zero, Device, Plant };

// "zero", "device" or "plant"; throws std::invalid_argument otherwise.
ModelEstimate parseModelEstimate(const std::string& text);
const char* modelEstimateName(ModelEstimate estimate) noexcept;

// Berghuis (30)-(31) and, with gamma unused, the known-parameter law (2)-(3).
struct BerghuisParams {
    Vec2 kp = Vec2::Constant(75.0);
    Vec2 kd = Vec2::Constant(40.0);
    double lambda0 = 0.5;
    double gamma = 15.0;  // Gamma = gamma I
    ModelEstimate initial_estimate = ModelEstimate::Device;
    double dt = 0.001;  // s, the control period

    // Throws std::invalid_argument naming the key ("controller.<section>.<key>").
    void validate(const std::string& section) const;
    bool operator==(const BerghuisParams&) const = default;
};

struct SlotineLiParams {
    Vec2 kd = Vec2::Constant(25.0);
    double lambda0 = 1.0;
    double gamma = 15.0;
    ModelEstimate initial_estimate = ModelEstimate::Device;
    double dt = 0.001;

    void validate() const;
    bool operator==(const SlotineLiParams&) const = default;
};

// tau = G_hat(q) - Kp e - Kd de: PD with the model's potential torque (gravity and, on
// the exoskeleton, the subject's passive springs) compensated.
struct PdGravityParams {
    Vec2 kp = Vec2::Constant(75.0);
    Vec2 kd = Vec2::Constant(40.0);
    ModelEstimate gravity_model = ModelEstimate::Plant;

    void validate() const;
    bool operator==(const PdGravityParams&) const = default;
};

}  // namespace exo
