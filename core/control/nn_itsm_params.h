#pragma once
// Parameters of the NN-ITSM controller (seed 000; DESIGN.md section 3). Defaults are
// the paper's where it gives them (alpha, beta, gamma1, gamma2, delta, Gammas = 2);
// hidden sizes, K and Gamma_theta are not in the paper: ours work on our plant.
#include "core/math/types.h"

namespace exo {

inline constexpr int kMaxHidden = 16;
inline constexpr int kThetaSize = 8;

struct HiddenSizes {
    int M = 5;
    int C = 5;
    int G = 5;
    int D = 5;

    bool operator==(const HiddenSizes&) const = default;
};

// Gamma_{1N}, Gamma_{2N} of (56) (scalar times identity) for N = M, C, G, D.
struct LearningRates {
    double M1 = 2.0, M2 = 2.0;
    double C1 = 2.0, C2 = 2.0;
    double G1 = 2.0, G2 = 2.0;
    double D1 = 2.0, D2 = 2.0;

    bool operator==(const LearningRates&) const = default;
};

struct NnItsmParams {
    Vec2 alpha = Vec2::Constant(1.0);
    Vec2 beta = Vec2::Constant(2.0);
    double gamma1 = 5.0 / 9.0;
    double gamma2 = 5.0 / 7.0;
    double delta = 0.2;
    Vec2 K = Vec2::Constant(1.0);
    double gamma_theta = 1.0;
    HiddenSizes hidden;
    LearningRates learning_rate;
    bool freeze_below_delta = true;
    double dt = 0.001;  // s, the control period

    // Throws std::invalid_argument naming the key, the value and what is valid.
    void validate() const;

    bool operator==(const NnItsmParams&) const = default;
};

}  // namespace exo
