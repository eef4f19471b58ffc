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

bool tpdoMappable(std::uint16_t index) {
    return index == kStatusword || index == kPositionActual || index == kVelocityActual ||
           index == kCurrentActual || index == kModesOfOperationDisplay;
}
bool rpdoMappable(std::uint16_t index) {
    return index == kControlword || index == kCurrentModeSetpoint || index == kModesOfOperation;
}

std::uint8_t bitsOf(std::uint16_t index) {
    switch (index) {
        case kPositionActual:
        case kVelocityActual:
            return 32;
        case kModesOfOperation:
        case kModesOfOperationDisplay:
            return 8;
        default:
            return 16;
    }
}

}  // namespace

Epos2ObjectDictionary::Epos2ObjectDictionary(int node) : node_(node) {
    for (int n = 0; n < 4; ++n) {
        rpdo[n].cob_id = canopen::rpdoId(n, node) | kPdoDisabled;
        tpdo[n].cob_id = canopen::tpdoId(n, node) | kPdoDisabled;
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
    const bool rpdo_comm = index >= kRpdoCommunication && index < kRpdoCommunication + 4;
    const bool tpdo_comm = index >= kTpdoCommunication && index < kTpdoCommunication + 4;
    const bool rpdo_map = index >= kRpdoMapping && index < kRpdoMapping + 4;
    const bool tpdo_map = index >= kTpdoMapping && index < kTpdoMapping + 4;
    if (rpdo_comm || tpdo_comm) {
        const PdoParameters& p =
            rpdo_comm ? rpdo[index - kRpdoCommunication] : tpdo[index - kTpdoCommunication];
        if (sub == 0) {
            v = 2;
            size = 1;
            return 0;
        }
        if (sub == 1) {
            v = p.cob_id;
            size = 4;
            return 0;
        }
        if (sub == 2) {
            v = p.transmission;
            size = 1;
            return 0;
        }
        return sdo::kAbortNoSubindex;
    }
    if (rpdo_map || tpdo_map) {
        const PdoParameters& p = rpdo_map ? rpdo[index - kRpdoMapping] : tpdo[index - kTpdoMapping];
        if (sub == 0) {
            v = static_cast<std::uint32_t>(p.mapping.size());
            size = 1;
            return 0;
        }
        if (sub > 8) return sdo::kAbortNoSubindex;
        v = p.words[sub - 1];
        size = 4;
        return 0;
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
            return sdo::kAbortNoObject;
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
            // The node-id part of a predefined COB-ID cannot change while valid.
            p.cob_id = value;
            return 0;
        }
        if (sub == 2) {
            if (size != 1) return sdo::kAbortLength;
            p.transmission = static_cast<std::uint8_t>(value);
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
    const bool mappable = receive ? rpdoMappable(e.index) : tpdoMappable(e.index);
    if (!mappable || e.subindex != 0 || e.bits != bitsOf(e.index)) return sdo::kAbortNotMappable;
    p.words[sub - 1] = value;
    return 0;
}

std::uint32_t Epos2ObjectDictionary::write(std::uint16_t index, std::uint8_t sub,
                                           const std::uint8_t* bytes, int size) noexcept {
    std::uint32_t value = 0;
    for (int b = 0; b < size && b < 4; ++b) value |= std::uint32_t{bytes[b]} << (8 * b);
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
            return sdo::kAbortNoObject;
    }
}

bool Epos2ObjectDictionary::readMapped(const canopen::PdoEntry& e, std::uint32_t& raw) noexcept {
    int size = 0;
    return readValue(e.index, e.subindex, raw, size) == 0;
}

bool Epos2ObjectDictionary::writeMapped(const canopen::PdoEntry& e, std::uint32_t raw) noexcept {
    std::uint8_t bytes[4];
    for (int b = 0; b < 4; ++b) bytes[b] = static_cast<std::uint8_t>(raw >> (8 * b));
    return write(e.index, e.subindex, bytes, e.bits / 8) == 0;
}

}  // namespace exo::hal::epos2
