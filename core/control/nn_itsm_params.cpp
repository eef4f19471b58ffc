#include "core/control/nn_itsm_params.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace exo {
namespace {

void requirePositive(double value, const std::string& key) {
    if (!std::isfinite(value) || value <= 0.0) {
        throw std::invalid_argument(
            fmt::format("controller.{} must be a positive number (got {})", key, value));
    }
}

void requireHidden(int value, const char* key) {
    if (value < 1 || value > kMaxHidden) {
        throw std::invalid_argument(
            fmt::format("controller.hidden.{} must be between 1 and {} neurons (got {})", key,
                        kMaxHidden, value));
    }
}

void requireFractionalPower(double value, const char* key) {
    if (!std::isfinite(value) || value <= 0.0 || value > 1.0) {
        throw std::invalid_argument(
            fmt::format("controller.{} must be in (0, 1], e.g. 5/9 or 5/7 (got {})", key, value));
    }
}

}  // namespace

void NnItsmParams::validate() const {
    for (int j = 0; j < kJoints; ++j) {
        requirePositive(alpha[j], fmt::format("alpha[{}]", j));
        requirePositive(beta[j], fmt::format("beta[{}]", j));
        requirePositive(K[j], fmt::format("K[{}]", j));
    }
    requireFractionalPower(gamma1, "gamma1");
    requireFractionalPower(gamma2, "gamma2");
    requirePositive(delta, "delta");
    requirePositive(gamma_theta, "gamma_theta");
    requireHidden(hidden.M, "M");
    requireHidden(hidden.C, "C");
    requireHidden(hidden.G, "G");
    requireHidden(hidden.D, "D");
    const auto& lr = learning_rate;
    requirePositive(lr.M1, "learning_rate.M1");
    requirePositive(lr.M2, "learning_rate.M2");
    requirePositive(lr.C1, "learning_rate.C1");
    requirePositive(lr.C2, "learning_rate.C2");
    requirePositive(lr.G1, "learning_rate.G1");
    requirePositive(lr.G2, "learning_rate.G2");
    requirePositive(lr.D1, "learning_rate.D1");
    requirePositive(lr.D2, "learning_rate.D2");
    requirePositive(dt, "dt");
}

}  // namespace exo
