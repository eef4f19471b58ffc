#pragma once
// The drive's own homing (CiA 402 homing mode, 0x6060 = 6) set up by SDO (not real-time): the
// method and its speeds, acceleration and current threshold in the drive's motor units, the
// home offset 0 (the offset is the master's home_angle, hal/README.md) and the software limits
// off (before homing the counts mean nothing); each read back. And back to current mode.
#include <cstdint>

#include "hal/canopen/sdo_client.h"
#include "hal/epos2/drive_config.h"

namespace exo::hal::epos2 {

struct HomingParameters {
    std::int8_t method = 1;                  // 0x6098
    std::uint32_t switch_search_rpm = 0;     // 0x6099 sub 1
    std::uint32_t zero_search_rpm = 0;       // 0x6099 sub 2
    std::uint32_t acceleration_rpm_s = 0;    // 0x609A
    std::uint16_t current_threshold_ma = 0;  // 0x2080
};

HomingParameters homingParametersFor(const DriveJointConfig& joint);

// From NMT pre-operational or operational with the drive not enabled.
void enterHomingMode(canopen::SdoClient& sdo, const HomingParameters& parameters);
void enterCurrentMode(canopen::SdoClient& sdo);

}  // namespace exo::hal::epos2
