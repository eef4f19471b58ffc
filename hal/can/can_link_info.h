#pragma once
// What a network interface says about itself, as `ip -details link show IFACE` reads it
// (rtnetlink RTM_GETLINK): whether it is a CAN interface and up, its kind ("can" for a real
// controller, "vcan" for a virtual one), and for a real controller its bitrate and its error
// state (IFLA_CAN_BITTIMING, IFLA_CAN_STATE). A virtual CAN interface has neither: vcan
// frames take no time, so there is no bitrate to report. Not real-time (a socket, a reply).
#include <cstdint>
#include <optional>
#include <string>

namespace exo::hal {

struct CanLinkInfo {
    std::string name;
    bool exists = false;
    bool is_can = false;                   // ARPHRD_CAN
    bool up = false;                       // IFF_UP
    std::string operstate;                 // "up", "down", "unknown", ... (RFC 2863)
    std::string kind;                      // IFLA_INFO_KIND: "can", "vcan", "vxcan", ...
    std::optional<std::uint32_t> bitrate;  // bit/s, where the interface reports one
    std::optional<std::string> can_state;  // "error-active", "error-warning", "error-passive",
                                           // "bus-off", "stopped", "sleeping"
    std::string error;                     // why it could not be read (empty: read)
};

CanLinkInfo readCanLink(const std::string& interface_name);

}  // namespace exo::hal
