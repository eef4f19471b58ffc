#include "hal/epos2/homing_setup.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "hal/epos2/epos2_objects.h"

namespace exo::hal::epos2 {
namespace {

std::uint32_t rpmOf(const DriveJointConfig& joint, double rad_per_s) {
    return static_cast<std::uint32_t>(std::lround(rad_per_s * joint.rpmPerRadPerSecond()));
}

void expectMode(canopen::SdoClient& sdo, std::int8_t mode, const char* name) {
    const auto held = static_cast<std::int8_t>(sdo.readUnsigned(kModesOfOperationDisplay, 0, 1));
    if (held == mode) return;
    throw canopen::SdoError(
        fmt::format("node {}: mode of operation display is {}, expected {} ({})", sdo.node(), held,
                    mode, name),
        0);
}

void expectBack(canopen::SdoClient& sdo, std::uint16_t index, std::uint8_t sub, int bytes,
                std::uint32_t expected, const char* what) {
    const std::uint32_t held = sdo.readUnsigned(index, sub, bytes);
    if (held == expected) return;
    throw canopen::SdoError(fmt::format("node {}: {} (0x{:04X} sub {}) reads back {}, expected {}",
                                        sdo.node(), what, index, sub, held, expected),
                            0);
}

}  // namespace

HomingParameters homingParametersFor(const DriveJointConfig& joint) {
    HomingParameters p;
    p.method = static_cast<std::int8_t>(joint.homing_method);
    p.switch_search_rpm = rpmOf(joint, joint.homing_switch_speed);
    p.zero_search_rpm = rpmOf(joint, joint.homing_zero_speed);
    p.acceleration_rpm_s = rpmOf(joint, joint.homing_acceleration);
    p.current_threshold_ma =
        static_cast<std::uint16_t>(std::lround(joint.homing_current_threshold * 1000.0));
    return p;
}

void enterHomingMode(canopen::SdoClient& sdo, const HomingParameters& p) {
    sdo.writeI8(kHomingMethod, 0, p.method);
    sdo.writeU32(kHomingSpeeds, 1, p.switch_search_rpm);
    sdo.writeU32(kHomingSpeeds, 2, p.zero_search_rpm);
    sdo.writeU32(kHomingAcceleration, 0, p.acceleration_rpm_s);
    sdo.writeU16(kCurrentThresholdForHoming, 0, p.current_threshold_ma);
    sdo.writeU32(kHomeOffset, 0, 0);
    sdo.writeU32(kSoftwarePositionLimit, 1, 0);
    sdo.writeU32(kSoftwarePositionLimit, 2, 0);
    sdo.writeI8(kModesOfOperation, 0, kHomingMode);
    expectBack(sdo, kHomingMethod, 0, 1, static_cast<std::uint8_t>(p.method), "the homing method");
    expectBack(sdo, kHomingSpeeds, 1, 4, p.switch_search_rpm, "the switch search speed (rpm)");
    expectBack(sdo, kHomingSpeeds, 2, 4, p.zero_search_rpm, "the zero search speed (rpm)");
    expectBack(sdo, kHomeOffset, 0, 4, 0, "the home offset");
    expectMode(sdo, kHomingMode, "homing mode");
}

void enterCurrentMode(canopen::SdoClient& sdo) {
    sdo.writeI8(kModesOfOperation, 0, kCurrentMode);
    expectMode(sdo, kCurrentMode, "current mode");
}

}  // namespace exo::hal::epos2
