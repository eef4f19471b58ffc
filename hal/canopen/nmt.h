#pragma once
// NMT commands, the SYNC frame and the heartbeat's NMT state byte (CiA 301).
#include <cstdint>

#include "hal/can/can_frame.h"
#include "hal/canopen/cob_id.h"

namespace exo::hal::canopen {

enum class NmtCommand : std::uint8_t {
    Start = 0x01,
    Stop = 0x02,
    EnterPreOperational = 0x80,
    ResetNode = 0x81,
    ResetCommunication = 0x82,
};

enum class NmtState : std::uint8_t {
    BootUp = 0x00,
    Stopped = 0x04,
    Operational = 0x05,
    PreOperational = 0x7F,
};

// node 0 addresses every node.
inline CanFrame makeNmtFrame(NmtCommand command, int node) noexcept {
    CanFrame f;
    f.id = kNmtId;
    f.dlc = 2;
    f.data[0] = static_cast<std::uint8_t>(command);
    f.data[1] = static_cast<std::uint8_t>(node);
    return f;
}

inline CanFrame makeSyncFrame() noexcept {
    CanFrame f;
    f.id = kSyncId;
    f.dlc = 0;
    return f;
}

inline CanFrame makeHeartbeatFrame(int node, NmtState state) noexcept {
    CanFrame f;
    f.id = heartbeatId(node);
    f.dlc = 1;
    f.data[0] = static_cast<std::uint8_t>(state);
    return f;
}

inline const char* nmtStateName(std::uint8_t state) noexcept {
    switch (state) {
        case 0x00:
            return "boot-up";
        case 0x04:
            return "stopped";
        case 0x05:
            return "operational";
        case 0x7F:
            return "pre-operational";
        default:
            return "unknown NMT state";
    }
}

}  // namespace exo::hal::canopen
