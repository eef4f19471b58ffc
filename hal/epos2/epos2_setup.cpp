#include "hal/epos2/epos2_setup.h"

#include <fmt/format.h>

#include "hal/canopen/cob_id.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal::epos2 {
namespace {

// Disable, remap, set the transmission type, re-enable (CiA 301's mapping procedure).
void mapPdo(canopen::SdoClient& sdo, std::uint16_t communication, std::uint16_t mapping,
            std::uint32_t cob_id, const canopen::PdoMapping& entries) {
    sdo.writeU32(communication, 1, cob_id | kPdoDisabled);
    sdo.writeU8(mapping, 0, 0);
    for (int i = 0; i < entries.size(); ++i) {
        sdo.writeU32(mapping, static_cast<std::uint8_t>(i + 1), entries.entry(i).mappingWord());
    }
    sdo.writeU8(mapping, 0, static_cast<std::uint8_t>(entries.size()));
    sdo.writeU8(communication, 2, kTransmissionOnSync);
    sdo.writeU32(communication, 1, cob_id);
}

}  // namespace

DriveIdentity readIdentity(canopen::SdoClient& sdo) {
    DriveIdentity id;
    id.device_type = sdo.readUnsigned(kDeviceType, 0, 4);
    id.name = sdo.readString(kDeviceName, 0);
    return id;
}

void configureDrive(canopen::SdoClient& sdo, const HeartbeatSetup& heartbeat) {
    const int node = sdo.node();
    sdo.writeI8(kModesOfOperation, 0, kCurrentMode);
    mapPdo(sdo, kRpdoCommunication, kRpdoMapping, canopen::rpdoId(0, node), kRpdo1Mapping);
    mapPdo(sdo, kTpdoCommunication, kTpdoMapping, canopen::tpdoId(0, node), kTpdo1Mapping);
    mapPdo(sdo, kTpdoCommunication + 1, kTpdoMapping + 1, canopen::tpdoId(1, node), kTpdo2Mapping);
    for (int pdo = 2; pdo < 4; ++pdo) {  // TPDO3/4 unused: off the bus
        sdo.writeU32(static_cast<std::uint16_t>(kTpdoCommunication + pdo), 1,
                     canopen::tpdoId(pdo, node) | kPdoDisabled);
    }
    sdo.writeU16(kProducerHeartbeat, 0, static_cast<std::uint16_t>(heartbeat.producer_ms));
    const std::uint32_t consumer =
        consumerHeartbeatEntry(heartbeat.master_node_id, heartbeat.master_timeout_ms);
    // Cleared first, so the drive watches for our first heartbeat, not the last one of a
    // master that died less than its timeout ago (the same entry written again would
    // leave that watch running, and it would fault the drive after we enabled it).
    sdo.writeU32(kConsumerHeartbeat, 1, 0);
    sdo.writeU32(kConsumerHeartbeat, 1, consumer);
    // Read back what matters: a drive that accepted the writes but ignores them is caught here.
    const auto mode = static_cast<std::int8_t>(sdo.readUnsigned(kModesOfOperationDisplay, 0, 1));
    if (mode != kCurrentMode) {
        throw canopen::SdoError("node " + std::to_string(node) + ": mode of operation display is " +
                                    std::to_string(mode) + ", expected -3 (current mode)",
                                0);
    }
    const std::uint32_t held = sdo.readUnsigned(kConsumerHeartbeat, 1, 4);
    if (held != consumer) {
        throw canopen::SdoError(
            fmt::format("node {}: heartbeat consumer 0x1016 sub 1 reads back 0x{:08X} (node {}, "
                        "{} ms), expected 0x{:08X} (the master, node {}, timeout {} ms): the "
                        "drive would not stop by itself when the master falls silent",
                        node, held, (held >> 16) & 0xFF, held & 0xFFFF, consumer,
                        heartbeat.master_node_id, heartbeat.master_timeout_ms),
            0);
    }
}

}  // namespace exo::hal::epos2
