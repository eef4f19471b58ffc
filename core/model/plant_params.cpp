#include "core/model/plant_params.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace exo {
namespace {

void requirePositive(double value, const std::string& name) {
    if (!std::isfinite(value) || value <= 0.0) {
        throw std::invalid_argument(
            fmt::format("plant.{} must be a positive number (got {})", name, value));
    }
}

void requireNonNegative(double value, const std::string& name) {
    if (!std::isfinite(value) || value < 0.0) {
        throw std::invalid_argument(
            fmt::format("plant.{} must be zero or positive (got {})", name, value));
    }
}

}  // namespace

void PlantParams::validate() const {
    for (int j = 0; j < kJoints; ++j) {
        const std::string idx = fmt::format("[{}]", j);
        requirePositive(links[j].mass, "links" + idx + ".mass");
        requirePositive(links[j].com, "links" + idx + ".com");
        requirePositive(links[j].inertia_com, "links" + idx + ".inertia_com");
        requirePositive(links[j].length, "links" + idx + ".length");
        const auto& a = actuators[j];
        requirePositive(a.torque_constant, "actuators" + idx + ".torque_constant");
        requirePositive(a.gear_ratio, "actuators" + idx + ".gear_ratio");
        requirePositive(a.current_limit, "actuators" + idx + ".current_limit");
        requireNonNegative(a.rotor_inertia, "actuators" + idx + ".rotor_inertia");
        if (!(a.efficiency > 0.0 && a.efficiency <= 1.0)) {
            throw std::invalid_argument(fmt::format(
                "plant.actuators{}.efficiency must be in (0, 1] (got {})", idx, a.efficiency));
        }
        requireNonNegative(friction[j].viscous, "friction" + idx + ".viscous");
        requireNonNegative(friction[j].coulomb, "friction" + idx + ".coulomb");
        requirePositive(friction[j].smoothing_velocity, "friction" + idx + ".smoothing_velocity");
        requireNonNegative(passive[j].stiffness, "passive" + idx + ".stiffness");
        requireNonNegative(passive[j].damping, "passive" + idx + ".damping");
        const auto& l = limits[j];
        if (!(l.position_min < l.position_max)) {
            throw std::invalid_argument(
                fmt::format("plant.limits{}: position_min ({}) must be below position_max ({})",
                            idx, l.position_min, l.position_max));
        }
        requirePositive(l.velocity_max, "limits" + idx + ".velocity_max");
        requirePositive(l.acceleration_max, "limits" + idx + ".acceleration_max");
        const auto& st = stops[j];
        if (!(st.position_min < st.position_max)) {
            throw std::invalid_argument(
                fmt::format("plant.stops{}: position_min ({}) must be below position_max ({})", idx,
                            st.position_min, st.position_max));
        }
        requireNonNegative(st.stiffness, "stops" + idx + ".stiffness");
        requireNonNegative(st.damping, "stops" + idx + ".damping");
    }
    requirePositive(sensor.encoder_counts_per_motor_rev, "sensor.encoder_counts_per_motor_rev");
    requirePositive(sensor.velocity_filter_cutoff_hz, "sensor.velocity_filter_cutoff_hz");
    requireNonNegative(sensor.velocity_noise_sigma, "sensor.velocity_noise_sigma");
    requireNonNegative(disturbance.frequency_hz, "disturbance.frequency_hz");
    if (!disturbance.offset.allFinite() || !disturbance.amplitude.allFinite()) {
        throw std::invalid_argument("plant.disturbance offset and amplitude must be finite");
    }
    requirePositive(gravity, "gravity");
    if (substeps < 1 || substeps > 100) {
        throw std::invalid_argument(
            fmt::format("plant.substeps must be between 1 and 100 (got {})", substeps));
    }
}

Vec2 PlantParams::torqueLimits() const {
    return Vec2(actuators[0].torqueLimit(), actuators[1].torqueLimit());
}

std::optional<double> parseNumberText(const std::string& text) {
    try {
        std::size_t used = 0;
        const double value = std::stod(text, &used);
        if (used == text.size()) return value;
    } catch (const std::logic_error&) {  // invalid_argument or out_of_range
    }
    return std::nullopt;
}

SubjectSpec parseSubject(const std::string& text) {
    if (text == "exo") return {"exo", std::nullopt};
    if (text == "s1") return {"s1", Anthropometry{72.0, 1.69}};
    if (text == "s2") return {"s2", Anthropometry{95.0, 1.88}};
    const auto colon = text.find(':');
    if (colon != std::string::npos) {
        const auto mass = parseNumberText(text.substr(0, colon));
        const auto height = parseNumberText(text.substr(colon + 1));
        if (mass && height) {
            const Anthropometry body{*mass, *height};
            armSegmentsFromAnthropometry(body);  // throws with the valid range
            return {text, body};
        }
    }
    throw std::invalid_argument(
        fmt::format("unknown subject '{}': expected exo, s1 (72 kg, 1.69 m), s2 (95 kg, 1.88 m) or "
                    "MASS:HEIGHT in kg and m, e.g. 80:1.75",
                    text));
}

}  // namespace exo
