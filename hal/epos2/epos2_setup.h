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
// Expects the drive in NMT pre-operational (PDO mapping can be changed only there).
void configureDrive(canopen::SdoClient& sdo, int heartbeat_producer_ms);

}  // namespace exo::hal::epos2
