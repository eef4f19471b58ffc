#pragma once
// Start-up configuration of one EPOS2 by SDO (not real-time): current mode, the PDO
// mapping of our cycle with transmission on SYNC, the heartbeat producer. Throws
// canopen::SdoError naming the object and the decoded abort code.
#include <string>

#include "hal/canopen/sdo_client.h"

namespace exo::hal::epos2 {

struct DriveIdentity {
    std::uint32_t device_type = 0;
    std::string name;  // 0x1008, read by a segmented upload when longer than 4 bytes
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

// Expects the drive in NMT pre-operational (PDO mapping can be changed only there).
// Reads back the mode and the heartbeat consumer entry: a drive that accepted a write
// but does not hold the value is refused with an SdoError saying what it holds.
void configureDrive(canopen::SdoClient& sdo, const HeartbeatSetup& heartbeat);

}  // namespace exo::hal::epos2
