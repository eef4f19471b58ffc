#pragma once
// Start-up configuration of one EPOS2 by SDO (not real-time): current mode, the PDO layout of
// our cycle (hal/README.md), the digital inputs (limit switches) and outputs (the brake), the
// drive's own safety parameters, the heartbeats; then each read back. Throws
// canopen::SdoError naming the object and the decoded abort code, or what the drive holds
// instead of what was written.
#include <cstdint>
#include <string>

#include "hal/canopen/sdo_client.h"
#include "hal/epos2/drive_config.h"

namespace exo::hal::epos2 {

// Who the drive is (0x1000, 0x1008, 0x1018, 0x2003): the commissioning record keeps it.
struct DriveIdentity {
    std::uint32_t device_type = 0;
    std::string name;  // 0x1008, read by a segmented upload when longer than 4 bytes
    std::uint32_t vendor_id = 0;
    std::uint32_t product_code = 0;
    std::uint32_t revision = 0;
    std::uint32_t serial_number = 0;
    std::uint16_t software_version = 0;  // 0x2003 sub 1, e.g. 0x2126
    std::uint16_t hardware_version = 0;  // 0x2003 sub 2
};

DriveIdentity readIdentity(canopen::SdoClient& sdo);

// What the drive is told about the heartbeats: its own period (0x1017) and the master's
// heartbeat it watches (0x1016 sub 1: the master's node id and the consumer timeout).
struct HeartbeatSetup {
    int producer_ms = 10;
    int master_node_id = 127;
    int master_timeout_ms = 50;
};

// 0x1016 sub 1 as CiA 301 lays it out: node id in bits 16..23, timeout (ms) in bits 0..15.
constexpr std::uint32_t consumerHeartbeatEntry(int node, int timeout_ms) {
    return (static_cast<std::uint32_t>(node & 0xFF) << 16) |
           (static_cast<std::uint32_t>(timeout_ms) & 0xFFFFu);
}

// The drive's own safety parameters as written and read back: the commissioning record keeps
// them, so a later session can tell a drive that was changed.
struct DriveParameters {
    std::uint16_t continuous_current_ma = 0;  // 0x6410 sub 1
    std::uint16_t output_current_ma = 0;      // 0x6410 sub 2
    std::uint32_t max_following_error = 0;    // 0x6065, counts
    std::int16_t quick_stop_option = 0;       // 0x605A
    std::int32_t software_limit_min = 0;      // 0x607D, counts (0 and 0: off)
    std::int32_t software_limit_max = 0;
    std::int32_t home_offset = 0;  // 0x607C: always 0 (the offset is home_angle)
};

// Our values for a joint: the software limits (counts from home) only when `referenced`,
// since before homing the counts mean nothing (0, 0 switches them off).
DriveParameters driveParametersFor(const DriveJointConfig& joint, double software_limit_margin,
                                   bool referenced);

struct DriveSetup {
    HeartbeatSetup heartbeat;
    // The transmission's direction: the drive's negative limit switch is the one its motor
    // reaches turning negative, the joint's low end when the motor turns with the joint.
    int direction = 1;
    PdoLayout layout = PdoLayout::Compact;
    int tpdo3_inhibit_100us = 10;
    DriveParameters parameters;
};

// Expects the drive in NMT pre-operational (PDO mapping can be changed only there). A drive
// that accepted a write but does not hold the value is refused with an SdoError saying what
// it holds.
void configureDrive(canopen::SdoClient& sdo, const DriveSetup& setup);

}  // namespace exo::hal::epos2
