#include "hal/epos2/epos2_object_dictionary.h"

#include <cstring>

#include "hal/canopen/cob_id.h"
#include "hal/canopen/sdo_protocol.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal::epos2 {
namespace sdo = canopen::sdo;
namespace {

constexpr char kName[] = "EPOS2 70/10 (emulated)";
constexpr std::uint32_t kDeviceTypeValue = 0x00020192;  // CiA 402 servo drive

bool isValidMode(std::int8_t m) {
    return m == 1 || m == 3 || m == 6 || m == 7 || m == -1 || m == -2 || m == -3 || m == -5 ||
           m == -6;
}

}  // namespace

int tpdoMappableBits(std::uint16_t index, std::uint8_t sub) noexcept {
    switch (index) {
        case kStatusword:
        case kCurrentActual:
            return sub == 0 ? 16 : 0;
        case kPositionActual:
        case kVelocityActual:
            return sub == 0 ? 32 : 0;
        case kModesOfOperationDisplay:
            return sub == 0 ? 8 : 0;
        case kDigitalInputFunctionalities:
            return sub == 1 ? 16 : 0;
        default:
            return 0;
    }
}

int rpdoMappableBits(std::uint16_t index, std::uint8_t sub) noexcept {
    switch (index) {
        case kControlword:
        case kCurrentModeSetpoint:
            return sub == 0 ? 16 : 0;
        case kModesOfOperation:
            return sub == 0 ? 8 : 0;
        case kDigitalOutputFunctionalities:
            return sub == 1 ? 16 : 0;
        default:
            return 0;
    }
}

Epos2ObjectDictionary::Epos2ObjectDictionary(int node)
    : Epos2ObjectDictionary(node, EmulatedDevice{}, node == 2 ? 1 : 0) {}

Epos2ObjectDictionary::Epos2ObjectDictionary(int node, const EmulatedDevice& device, int joint)
    : node_(node) {
    resetCommunication();
    serial_number = device.joints[joint].serial_number;
    motor.continuous_current_ma = device.continuous_current_limit_ma;
    motor.output_current_ma = device.output_current_limit_ma;
    inputs.execution = device.input_execution_mask;
}

void Epos2ObjectDictionary::resetCommunication() noexcept {
    for (int n = 0; n < 4; ++n) {
        rpdo[n] = PdoParameters{};
        tpdo[n] = PdoParameters{};
        rpdo[n].cob_id = canopen::rpdoId(n, node_) | kPdoDisabled;
        tpdo[n].cob_id = canopen::tpdoId(n, node_) | kPdoDisabled;
    }
    heartbeat_producer_ms = 0;
    heartbeat_consumer = 0;
}

std::uint32_t Epos2ObjectDictionary::readPdo(std::uint16_t index, std::uint8_t sub,
                                             std::uint32_t& v, int& size) noexcept {
    const bool rpdo_comm = index >= kRpdoCommunication && index < kRpdoCommunication + 4;
    const bool rpdo_map = index >= kRpdoMapping && index < kRpdoMapping + 4;
    const bool tpdo_map = index >= kTpdoMapping && index < kTpdoMapping + 4;
    auto answer = [&](std::uint32_t value, int bytes) -> std::uint32_t {
        v = value;
        size = bytes;
        return 0;
    };
    if (rpdo_map || tpdo_map) {
        const PdoParameters& p = rpdo_map ? rpdo[index - kRpdoMapping] : tpdo[index - kTpdoMapping];
        if (sub == 0) return answer(static_cast<std::uint32_t>(p.mapping.size()), 1);
        if (sub > 8) return sdo::kAbortNoSubindex;
        return answer(p.words[sub - 1], 4);
    }
    const PdoParameters& p =
        rpdo_comm ? rpdo[index - kRpdoCommunication] : tpdo[index - kTpdoCommunication];
    switch (sub) {
        case 0:
            return answer(rpdo_comm ? 2 : 5, 1);
        case 1:
            return answer(p.cob_id, 4);
        case 2:
            return answer(p.transmission, 1);
        case 3:
            return rpdo_comm ? sdo::kAbortNoSubindex : answer(p.inhibit_100us, 2);
        case 5:
            return rpdo_comm ? sdo::kAbortNoSubindex : answer(p.event_timer_ms, 2);
        default:
            return sdo::kAbortNoSubindex;
    }
}

std::uint32_t Epos2ObjectDictionary::readValue(std::uint16_t index, std::uint8_t sub,
                                               std::uint32_t& v, int& size) noexcept {
    auto scalar = [&](std::uint32_t value, int bytes) -> std::uint32_t {
        if (sub != 0) return sdo::kAbortNoSubindex;
        v = value;
        size = bytes;
        return 0;
    };
    const unsigned base = index & 0xFF00u;
    if ((index & 0xFFu) < 4 && (base == kRpdoCommunication || base == kRpdoMapping ||
                                base == kTpdoCommunication || base == kTpdoMapping)) {
        return readPdo(index, sub, v, size);
    }
    switch (index) {
        case kDeviceType:
            return scalar(kDeviceTypeValue, 4);
        case kErrorRegister:
            return scalar(error_register, 1);
        case kProducerHeartbeat:
            return scalar(heartbeat_producer_ms, 2);
        case kConsumerHeartbeat:
            if (sub == 0) {
                v = 1;
                size = 1;
                return 0;
            }
            if (sub == 1) {
                v = heartbeat_consumer;
                size = 4;
                return 0;
            }
            return sdo::kAbortNoSubindex;
        case kCurrentModeSetpoint:
            return scalar(static_cast<std::uint16_t>(current_setpoint), 2);
        case kControlword:
            return scalar(controlword, 2);
        case kStatusword:
            return scalar(values.statusword, 2);
        case kModesOfOperation:
            return scalar(static_cast<std::uint8_t>(mode), 1);
        case kModesOfOperationDisplay:
            return scalar(static_cast<std::uint8_t>(mode), 1);
        case kPositionActual:
            return scalar(static_cast<std::uint32_t>(values.position), 4);
        case kVelocityActual:
            return scalar(static_cast<std::uint32_t>(values.velocity), 4);
        case kCurrentActual:
            return scalar(static_cast<std::uint16_t>(values.current), 2);
        default:
            return readDevice(index, sub, v, size);
    }
}

std::uint32_t Epos2ObjectDictionary::read(std::uint16_t index, std::uint8_t subindex,
                                          std::uint8_t* bytes, int& size) noexcept {
    if (index == kDeviceName) {
        if (subindex != 0) return sdo::kAbortNoSubindex;
        size = static_cast<int>(sizeof(kName) - 1);
        std::memcpy(bytes, kName, static_cast<std::size_t>(size));
        return 0;
    }
    std::uint32_t value = 0;
    const std::uint32_t abort = readValue(index, subindex, value, size);
    if (abort != 0) return abort;
    for (int b = 0; b < size; ++b) bytes[b] = static_cast<std::uint8_t>(value >> (8 * b));
    return 0;
}

std::uint32_t Epos2ObjectDictionary::writePdo(std::array<PdoParameters, 4>& pdos, int n,
                                              bool mapping, std::uint8_t sub, std::uint32_t value,
                                              int size, bool receive) noexcept {
    PdoParameters& p = pdos[n];
    if (!mapping) {
        if (sub == 0) return sdo::kAbortReadOnly;
        if (sub == 1) {
            if (size != 4) return sdo::kAbortLength;
            p.cob_id = value;
            return 0;
        }
        if (sub == 2) {
            if (size != 1) return sdo::kAbortLength;
            // 241..253 are reserved; 252/253 (RTR only) are not for RPDOs either.
            if (value > 240 && value < 254) return sdo::kAbortValueRange;
            p.transmission = static_cast<std::uint8_t>(value);
            return 0;
        }
        if (!receive && (sub == 3 || sub == 5)) {
            if (size != 2) return sdo::kAbortLength;
            // CiA 301: the inhibit time may not change while the PDO is valid.
            if (sub == 3 && p.enabled()) return sdo::kAbortDeviceState;
            (sub == 3 ? p.inhibit_100us : p.event_timer_ms) = static_cast<std::uint16_t>(value);
            return 0;
        }
        return sdo::kAbortNoSubindex;
    }
    if (!pre_operational || p.enabled()) return sdo::kAbortDeviceState;
    if (sub == 0) {
        if (size != 1) return sdo::kAbortLength;
        if (value > 8) return sdo::kAbortValueRange;
        canopen::PdoMapping rebuilt;
        for (std::uint32_t i = 0; i < value; ++i) {
            if (!rebuilt.add(canopen::PdoEntry::fromMappingWord(p.words[i]))) {
                return sdo::kAbortMappingTooLong;
            }
        }
        p.mapping = rebuilt;
        return 0;
    }
    if (sub > 8) return sdo::kAbortNoSubindex;
    if (size != 4) return sdo::kAbortLength;
    if (p.mapping.size() != 0) return sdo::kAbortDeviceState;  // sub 0 must be 0 first
    const canopen::PdoEntry e = canopen::PdoEntry::fromMappingWord(value);
    const int bits =
        receive ? rpdoMappableBits(e.index, e.subindex) : tpdoMappableBits(e.index, e.subindex);
    if (bits == 0 || e.bits != bits) return sdo::kAbortNotMappable;
    p.words[sub - 1] = value;
    return 0;
}

std::uint32_t Epos2ObjectDictionary::write(std::uint16_t index, std::uint8_t sub,
                                           const std::uint8_t* bytes, int size) noexcept {
    std::uint32_t value = 0;
    for (int b = 0; b < size && b < 4; ++b) value |= std::uint32_t{bytes[b]} << (8 * b);
    if (size > 4) return sdo::kAbortLength;
    return writeValue(index, sub, value, size);
}

std::uint32_t Epos2ObjectDictionary::writeValue(std::uint16_t index, std::uint8_t sub,
                                                std::uint32_t value, int size) noexcept {
    auto expect = [&](int bytes_expected) -> std::uint32_t {
        if (sub != 0) return sdo::kAbortNoSubindex;
        return size == bytes_expected ? 0 : sdo::kAbortLength;
    };
    if (index >= kRpdoCommunication && index < kRpdoCommunication + 4) {
        return writePdo(rpdo, index - kRpdoCommunication, false, sub, value, size, true);
    }
    if (index >= kTpdoCommunication && index < kTpdoCommunication + 4) {
        return writePdo(tpdo, index - kTpdoCommunication, false, sub, value, size, false);
    }
    if (index >= kRpdoMapping && index < kRpdoMapping + 4) {
        return writePdo(rpdo, index - kRpdoMapping, true, sub, value, size, true);
    }
    if (index >= kTpdoMapping && index < kTpdoMapping + 4) {
        return writePdo(tpdo, index - kTpdoMapping, true, sub, value, size, false);
    }
    std::uint32_t abort = 0;
    switch (index) {
        case kProducerHeartbeat:
            if ((abort = expect(2)) == 0) heartbeat_producer_ms = static_cast<std::uint16_t>(value);
            return abort;
        case kConsumerHeartbeat:
            if (sub != 1) return sub == 0 ? sdo::kAbortReadOnly : sdo::kAbortNoSubindex;
            if (size != 4) return sdo::kAbortLength;
            heartbeat_consumer = value;
            return 0;
        case kCurrentModeSetpoint:
            if ((abort = expect(2)) == 0) current_setpoint = static_cast<std::int16_t>(value);
            return abort;
        case kControlword:
            if ((abort = expect(2)) == 0) {
                controlword = static_cast<std::uint16_t>(value);
                controlword_written = true;
            }
            return abort;
        case kModesOfOperation: {
            if ((abort = expect(1)) != 0) return abort;
            const auto m = static_cast<std::int8_t>(value);
            if (!isValidMode(m)) return sdo::kAbortValueRange;
            mode = m;
            return 0;
        }
        case kDeviceType:
        case kErrorRegister:
        case kDeviceName:
        case kStatusword:
        case kModesOfOperationDisplay:
        case kPositionActual:
        case kVelocityActual:
        case kCurrentActual:
            return sdo::kAbortReadOnly;
        default:
            return writeDevice(index, sub, value, size);
    }
}

bool Epos2ObjectDictionary::readMapped(const canopen::PdoEntry& e, std::uint32_t& raw) noexcept {
    int size = 0;
    return readValue(e.index, e.subindex, raw, size) == 0;
}

bool Epos2ObjectDictionary::writeMapped(const canopen::PdoEntry& e, std::uint32_t raw) noexcept {
    const std::uint32_t value = e.bits >= 32 ? raw : raw & ((1u << e.bits) - 1u);
    return writeValue(e.index, e.subindex, value, e.bits / 8) == 0;
}

}  // namespace exo::hal::epos2
