#pragma once
// CANopen (CiA 301) predefined connection set: the default COB-IDs of a node.
#include <cstdint>

#include "hal/can/can_frame.h"

namespace exo::hal::canopen {

inline constexpr std::uint32_t kNmtId = 0x000;
inline constexpr std::uint32_t kSyncId = 0x080;
inline constexpr std::uint32_t kEmcyBase = 0x080;
inline constexpr std::uint32_t kTpdoBase[4] = {0x180, 0x280, 0x380, 0x480};
inline constexpr std::uint32_t kRpdoBase[4] = {0x200, 0x300, 0x400, 0x500};
inline constexpr std::uint32_t kSdoServerToClientBase = 0x580;
inline constexpr std::uint32_t kSdoClientToServerBase = 0x600;
inline constexpr std::uint32_t kHeartbeatBase = 0x700;

constexpr std::uint32_t emcyId(int node) { return kEmcyBase + static_cast<std::uint32_t>(node); }
constexpr std::uint32_t tpdoId(int pdo, int node) {  // pdo: 0..3 for TPDO1..4
    return kTpdoBase[pdo] + static_cast<std::uint32_t>(node);
}
constexpr std::uint32_t rpdoId(int pdo, int node) {
    return kRpdoBase[pdo] + static_cast<std::uint32_t>(node);
}
constexpr std::uint32_t sdoResponseId(int node) {
    return kSdoServerToClientBase + static_cast<std::uint32_t>(node);
}
constexpr std::uint32_t sdoRequestId(int node) {
    return kSdoClientToServerBase + static_cast<std::uint32_t>(node);
}
constexpr std::uint32_t heartbeatId(int node) {
    return kHeartbeatBase + static_cast<std::uint32_t>(node);
}
// The node id carried in the low 7 bits of a predefined COB-ID.
constexpr int nodeOf(std::uint32_t cob_id) { return static_cast<int>(cob_id & 0x7F); }
constexpr std::uint32_t functionOf(std::uint32_t cob_id) { return cob_id & 0x780; }

}  // namespace exo::hal::canopen
