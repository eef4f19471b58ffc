#pragma once
// The CAN part of the station check: the interface as `ip -details link` shows it (state,
// kind, bitrate where it reports one: a real controller does, vcan does not) and each drive's
// presence by an SDO read of its identity (0x1018; the drives produce no heartbeat before a
// master configures them). Read-only: nothing is written to the drives.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/math/types.h"
#include "hal/can/can_link_info.h"
#include "hal/hardware_backend.h"
#include "services/station/station_findings.h"

namespace exo::services {

struct DrivePresence {
    int joint = 0;
    int node = 0;
    bool present = false;
    std::uint32_t serial_number = 0;
    std::uint32_t vendor_id = 0;
    std::uint32_t product_code = 0;
    std::string error;  // why not present
};

struct CanCheck {
    std::string backend;  // "can:can0", "can-emulated"
    bool emulated = false;
    std::optional<hal::CanLinkInfo> link;  // a real interface's
    std::uint32_t configured_bitrate = 0;  // drives.yaml's
    std::array<DrivePresence, kJoints> drives{};
    std::string in_use;  // who holds the interface (then nothing was asked)

    nlohmann::json toJson() const;
};

// `backend`: the caller's bench (GUI), or null for one made here from `backend_name`.
CanCheck checkCan(const std::string& backend_name, const std::string& drives_path,
                  hal::HardwareBackend* backend, std::vector<Finding>& findings);

}  // namespace exo::services
