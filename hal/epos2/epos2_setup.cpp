#include "hal/epos2/epos2_setup.h"

#include <cmath>

#include <fmt/format.h>

#include "hal/canopen/cob_id.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal::epos2 {
namespace {

// Disable, remap, set the transmission type, re-enable (CiA 301's mapping procedure).
void mapPdo(canopen::SdoClient& sdo, std::uint16_t communication, std::uint16_t mapping,
            std::uint32_t cob_id, const canopen::PdoMapping& entries, std::uint8_t transmission) {
    sdo.writeU32(communication, 1, cob_id | kPdoDisabled);
    sdo.writeU8(mapping, 0, 0);
    for (int i = 0; i < entries.size(); ++i) {
        sdo.writeU32(mapping, static_cast<std::uint8_t>(i + 1), entries.entry(i).mappingWord());
    }
    sdo.writeU8(mapping, 0, static_cast<std::uint8_t>(entries.size()));
    sdo.writeU8(communication, 2, transmission);
    sdo.writeU32(communication, 1, cob_id);
}

void disablePdo(canopen::SdoClient& sdo, std::uint16_t communication, std::uint32_t cob_id) {
    sdo.writeU32(communication, 1, cob_id | kPdoDisabled);
}

// A value written must read back as written: anything else is a drive that ignores us.
void expectBack(canopen::SdoClient& sdo, std::uint16_t index, std::uint8_t sub, int bytes,
                std::uint32_t expected, const char* what) {
    const std::uint32_t held = sdo.readUnsigned(index, sub, bytes);
    const std::uint32_t mask = bytes >= 4 ? 0xFFFFFFFFu : (1u << (8 * bytes)) - 1u;
    if ((held & mask) == (expected & mask)) return;
    throw canopen::SdoError(
        fmt::format("node {}: {} (0x{:04X} sub {}) reads back 0x{:X}, expected 0x{:X}", sdo.node(),
                    what, index, sub, held & mask, expected & mask),
        0);
}

void mapCycle(canopen::SdoClient& sdo, const DriveSetup& setup) {
    const int node = sdo.node();
    mapPdo(sdo, kRpdoCommunication, kRpdoMapping, canopen::rpdoId(0, node), kRpdo1SetpointMapping,
           kTransmissionOnSync);
    mapPdo(sdo, kRpdoCommunication + 1, kRpdoMapping + 1, canopen::rpdoId(1, node), kRpdo2Mapping,
           kTransmissionAsync);
    for (int pdo = 2; pdo < 4; ++pdo) {
        disablePdo(sdo, static_cast<std::uint16_t>(kRpdoCommunication + pdo),
                   canopen::rpdoId(pdo, node));
    }
    if (setup.layout == PdoLayout::Compact) {
        mapPdo(sdo, kTpdoCommunication, kTpdoMapping, canopen::tpdoId(0, node),
               kTpdo1CompactMapping, kTransmissionOnSync);
        disablePdo(sdo, kTpdoCommunication + 1, canopen::tpdoId(1, node));
    } else {
        mapPdo(sdo, kTpdoCommunication, kTpdoMapping, canopen::tpdoId(0, node), kTpdo1Mapping,
               kTransmissionOnSync);
        mapPdo(sdo, kTpdoCommunication + 1, kTpdoMapping + 1, canopen::tpdoId(1, node),
               kTpdo2Mapping, kTransmissionOnSync);
    }
    // TPDO3, on change: the limit switches, no more often than its inhibit time.
    disablePdo(sdo, kTpdoCommunication + 2, canopen::tpdoId(2, node));
    sdo.writeU16(kTpdoCommunication + 2, 3, static_cast<std::uint16_t>(setup.tpdo3_inhibit_100us));
    mapPdo(sdo, kTpdoCommunication + 2, kTpdoMapping + 2, canopen::tpdoId(2, node), kTpdo3Mapping,
           kTransmissionAsync);
    disablePdo(sdo, kTpdoCommunication + 3, canopen::tpdoId(3, node));
}

constexpr std::uint16_t kLimitSwitchBits =
    (1u << kInputFunctionNegativeLimitSwitch) | (1u << kInputFunctionPositiveLimitSwitch);

// Input 1 (the switch at the joint's low end) and input 2 (the high end) as the limit switches
// the motor's directions reach, both acted on by the drive itself (execution mask): a switch
// reached faults it. Output 1 the brake (general purpose A), output 2 ready/fault, in series
// with it; the brake engaged until the cycle releases it.
void configureInputsAndOutputs(canopen::SdoClient& sdo, int direction) {
    const bool with_joint = direction > 0;
    sdo.writeU16(
        kDigitalInputConfiguration, 1,
        with_joint ? kInputFunctionNegativeLimitSwitch : kInputFunctionPositiveLimitSwitch);
    sdo.writeU16(
        kDigitalInputConfiguration, 2,
        with_joint ? kInputFunctionPositiveLimitSwitch : kInputFunctionNegativeLimitSwitch);
    sdo.writeU16(kDigitalInputFunctionalities, 2, kLimitSwitchBits);  // mask
    sdo.writeU16(kDigitalInputFunctionalities, 3, 0);                 // polarity: active high
    sdo.writeU16(kDigitalInputFunctionalities, 4, kLimitSwitchBits);  // execution mask
    sdo.writeU16(kDigitalOutputConfiguration, 1, kOutputFunctionGeneralPurposeA);
    sdo.writeU16(kDigitalOutputConfiguration, 2, kOutputFunctionReadyFault);
    sdo.writeU16(kDigitalOutputFunctionalities, 2, kBrakeReleaseBit | kReadyBit);  // mask
    sdo.writeU16(kDigitalOutputFunctionalities, 3, 0);                             // polarity
    sdo.writeU16(kDigitalOutputFunctionalities, 1, 0);  // the brake engaged
    expectBack(sdo, kDigitalInputFunctionalities, 4, 2, kLimitSwitchBits,
               "the limit switches' execution mask");
    expectBack(sdo, kDigitalOutputConfiguration, 1, 2, kOutputFunctionGeneralPurposeA,
               "the brake's output (general purpose A)");
}

void writeParameters(canopen::SdoClient& sdo, const DriveParameters& p) {
    sdo.writeU16(kMotorData, 1, p.continuous_current_ma);
    sdo.writeU16(kMotorData, 2, p.output_current_ma);
    sdo.writeU32(kMaxFollowingError, 0, p.max_following_error);
    sdo.writeU16(kQuickStopOptionCode, 0, static_cast<std::uint16_t>(p.quick_stop_option));
    sdo.writeU32(kSoftwarePositionLimit, 1, static_cast<std::uint32_t>(p.software_limit_min));
    sdo.writeU32(kSoftwarePositionLimit, 2, static_cast<std::uint32_t>(p.software_limit_max));
    sdo.writeU32(kHomeOffset, 0, static_cast<std::uint32_t>(p.home_offset));
    expectBack(sdo, kMotorData, 1, 2, p.continuous_current_ma, "the continuous current limit");
    expectBack(sdo, kMotorData, 2, 2, p.output_current_ma, "the output current limit");
    expectBack(sdo, kMaxFollowingError, 0, 4, p.max_following_error, "the maximal following error");
    expectBack(sdo, kQuickStopOptionCode, 0, 2, static_cast<std::uint16_t>(p.quick_stop_option),
               "the quick-stop option code");
    expectBack(sdo, kSoftwarePositionLimit, 1, 4, static_cast<std::uint32_t>(p.software_limit_min),
               "the minimal software position limit");
    expectBack(sdo, kSoftwarePositionLimit, 2, 4, static_cast<std::uint32_t>(p.software_limit_max),
               "the maximal software position limit");
    expectBack(sdo, kHomeOffset, 0, 4, static_cast<std::uint32_t>(p.home_offset),
               "the home offset");
}

}  // namespace

DriveIdentity readIdentity(canopen::SdoClient& sdo) {
    DriveIdentity id;
    id.device_type = sdo.readUnsigned(kDeviceType, 0, 4);
    id.name = sdo.readString(kDeviceName, 0);
    id.vendor_id = sdo.readUnsigned(kIdentity, 1, 4);
    id.product_code = sdo.readUnsigned(kIdentity, 2, 4);
    id.revision = sdo.readUnsigned(kIdentity, 3, 4);
    id.serial_number = sdo.readUnsigned(kIdentity, 4, 4);
    id.software_version = static_cast<std::uint16_t>(sdo.readUnsigned(kVersion, 1, 2));
    id.hardware_version = static_cast<std::uint16_t>(sdo.readUnsigned(kVersion, 2, 2));
    return id;
}

DriveParameters driveParametersFor(const DriveJointConfig& joint, double software_limit_margin,
                                   bool referenced) {
    DriveParameters p;
    p.continuous_current_ma =
        static_cast<std::uint16_t>(std::lround(joint.continuous_current_limit * 1000.0));
    p.output_current_ma = static_cast<std::uint16_t>(std::lround(joint.current_limit * 1000.0));
    // Position modes only (homing moves by the drive's own position loop): a motor turn.
    p.max_following_error = static_cast<std::uint32_t>(joint.encoder_counts_per_motor_rev);
    p.quick_stop_option = 2;  // slow down on the quick-stop ramp, then switch on disabled
    if (referenced) {
        const double a = joint.countsAt(joint.position_min - software_limit_margin);
        const double b = joint.countsAt(joint.position_max + software_limit_margin);
        p.software_limit_min = static_cast<std::int32_t>(std::lround(std::min(a, b)));
        p.software_limit_max = static_cast<std::int32_t>(std::lround(std::max(a, b)));
    }
    return p;
}

void configureDrive(canopen::SdoClient& sdo, const DriveSetup& setup) {
    const int node = sdo.node();
    sdo.writeI8(kModesOfOperation, 0, kCurrentMode);
    mapCycle(sdo, setup);
    configureInputsAndOutputs(sdo, setup.direction);
    writeParameters(sdo, setup.parameters);
    sdo.writeU16(kProducerHeartbeat, 0, static_cast<std::uint16_t>(setup.heartbeat.producer_ms));
    const std::uint32_t consumer =
        consumerHeartbeatEntry(setup.heartbeat.master_node_id, setup.heartbeat.master_timeout_ms);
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
                        setup.heartbeat.master_node_id, setup.heartbeat.master_timeout_ms),
            0);
    }
}

}  // namespace exo::hal::epos2
