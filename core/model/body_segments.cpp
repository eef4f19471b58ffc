#include "core/model/body_segments.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace exo {
namespace {

// Winter's table: segment mass / body mass, length / height, CoM / length from the
// proximal end, radius of gyration about the CoM / length.
constexpr double kUpperArmMass = 0.028;
constexpr double kUpperArmLength = 0.186;
constexpr double kUpperArmCom = 0.436;
constexpr double kUpperArmGyration = 0.322;
constexpr double kForearmHandMass = 0.022;
constexpr double kForearmLength = 0.146;
constexpr double kForearmHandCom = 0.682;
constexpr double kForearmHandGyration = 0.468;

Segment segment(double body_mass, double height, double mass_ratio, double length_ratio,
                double com_ratio, double gyration_ratio) {
    Segment s;
    s.mass = mass_ratio * body_mass;
    s.length = length_ratio * height;
    s.com = com_ratio * s.length;
    const double radius = gyration_ratio * s.length;
    s.inertia_com = s.mass * radius * radius;
    return s;
}

}  // namespace

ArmSegments armSegmentsFromAnthropometry(const Anthropometry& body) {
    if (!std::isfinite(body.body_mass) || body.body_mass < kBodyMassMin ||
        body.body_mass > kBodyMassMax) {
        throw std::invalid_argument(
            fmt::format("body mass {} kg is outside the supported range {}..{} kg", body.body_mass,
                        kBodyMassMin, kBodyMassMax));
    }
    if (!std::isfinite(body.height) || body.height < kHeightMin || body.height > kHeightMax) {
        throw std::invalid_argument(
            fmt::format("height {} m is outside the supported range {:.1f}..{:.1f} m", body.height,
                        kHeightMin, kHeightMax));
    }
    ArmSegments arm;
    arm.upper_arm = segment(body.body_mass, body.height, kUpperArmMass, kUpperArmLength,
                            kUpperArmCom, kUpperArmGyration);
    arm.forearm_hand = segment(body.body_mass, body.height, kForearmHandMass, kForearmLength,
                               kForearmHandCom, kForearmHandGyration);
    return arm;
}

}  // namespace exo
