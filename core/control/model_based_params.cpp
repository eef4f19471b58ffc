#include "core/control/model_based_params.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace exo {
namespace {

void requirePositive(double value, const std::string& key) {
    if (!std::isfinite(value) || value <= 0.0) {
        throw std::invalid_argument(
            fmt::format("controller.{} must be a positive number (got {})", key, value));
    }
}

void requirePositive(const Vec2& value, const std::string& key) {
    for (int j = 0; j < kJoints; ++j) requirePositive(value[j], fmt::format("{}[{}]", key, j));
}

}  // namespace

ModelEstimate parseModelEstimate(const std::string& text) {
    if (text == "zero") return ModelEstimate::Zero;
    if (text == "device") return ModelEstimate::Device;
    if (text == "plant") return ModelEstimate::Plant;
    throw std::invalid_argument(fmt::format(
        "'{}' is not a model estimate: expected zero, device (the device without its load) "
        "or plant (the plant as simulated)",
        text));
}

const char* modelEstimateName(ModelEstimate estimate) noexcept {
    switch (estimate) {
        case ModelEstimate::Zero:
            return "zero";
        case ModelEstimate::Device:
            return "device";
        case ModelEstimate::Plant:
            return "plant";
    }
    return "?";
}

void BerghuisParams::validate(const std::string& section) const {
    requirePositive(kp, section + ".kp");
    requirePositive(kd, section + ".kd");
    requirePositive(lambda0, section + ".lambda0");
    requirePositive(gamma, section + ".gamma");
    requirePositive(dt, section + ".dt");
}

void SlotineLiParams::validate() const {
    requirePositive(kd, "slotine-li.kd");
    requirePositive(lambda0, "slotine-li.lambda0");
    requirePositive(gamma, "slotine-li.gamma");
    requirePositive(dt, "slotine-li.dt");
}

void PdGravityParams::validate() const {
    requirePositive(kp, "pd.kp");
    requirePositive(kd, "pd.kd");
}

}  // namespace exo
