// The device's objects of the emulated EPOS2 (beyond the communication objects): identity
// and versions (read-only), digital inputs and outputs, homing, motor data, the stored
// limits. Range checks where the drive has them; what we emulate only, otherwise.
#include "hal/canopen/sdo_protocol.h"
#include "hal/epos2/epos2_object_dictionary.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal::epos2 {
namespace sdo = canopen::sdo;
namespace {

// A record's entry: sub 0 the highest sub-index, read-only.
struct Record {
    std::uint8_t sub;
    std::uint32_t& v;
    int& size;
    std::uint32_t answer(std::uint32_t value, int bytes) const noexcept {
        v = value;
        size = bytes;
        return 0;
    }
};

bool emulatedHomingMethod(std::int8_t m) {
    return m == kHomingNegativeLimitSwitchAndIndex || m == kHomingPositiveLimitSwitchAndIndex ||
           m == kHomingCurrentThresholdPositiveAndIndex ||
           m == kHomingCurrentThresholdNegativeAndIndex || m == kHomingIndexNegative ||
           m == kHomingIndexPositive || m == kHomingActualPosition;
}

bool validQuickStopOption(std::int16_t code) {
    return code == 0 || code == 1 || code == 2 || code == 5 || code == 6;
}

}  // namespace

std::uint32_t Epos2ObjectDictionary::readDevice(std::uint16_t index, std::uint8_t sub,
                                                std::uint32_t& v, int& size) noexcept {
    const Record r{sub, v, size};
    auto scalar = [&](std::uint32_t value, int bytes) -> std::uint32_t {
        return sub == 0 ? r.answer(value, bytes) : sdo::kAbortNoSubindex;
    };
    auto u32 = [](std::int32_t x) { return static_cast<std::uint32_t>(x); };
    switch (index) {
        case kIdentity: {
            const std::uint32_t entries[] = {vendor_id, product_code, revision, serial_number};
            if (sub == 0) return r.answer(4, 1);
            return sub <= 4 ? r.answer(entries[sub - 1], 4) : sdo::kAbortNoSubindex;
        }
        case kVersion: {
            const std::uint16_t entries[] = {software_version, hardware_version, application_number,
                                             application_version};
            if (sub == 0) return r.answer(4, 1);
            return sub <= 4 ? r.answer(entries[sub - 1], 2) : sdo::kAbortNoSubindex;
        }
        case kDigitalInputConfiguration:
            if (sub == 0) return r.answer(kDigitalInputs, 1);
            return sub <= kDigitalInputs ? r.answer(inputs.function[sub - 1], 2)
                                         : sdo::kAbortNoSubindex;
        case kDigitalInputFunctionalities: {
            const std::uint16_t entries[] = {values.inputs, inputs.mask, inputs.polarity,
                                             inputs.execution};
            if (sub == 0) return r.answer(4, 1);
            return sub <= 4 ? r.answer(entries[sub - 1], 2) : sdo::kAbortNoSubindex;
        }
        case kDigitalOutputFunctionalities: {
            const std::uint16_t entries[] = {outputs.state, outputs.mask, outputs.polarity};
            if (sub == 0) return r.answer(3, 1);
            return sub <= 3 ? r.answer(entries[sub - 1], 2) : sdo::kAbortNoSubindex;
        }
        case kDigitalOutputConfiguration:
            if (sub == 0) return r.answer(kDigitalOutputs, 1);
            return sub <= kDigitalOutputs ? r.answer(outputs.function[sub - 1], 2)
                                          : sdo::kAbortNoSubindex;
        case kCurrentThresholdForHoming:
            return scalar(homing.current_threshold_ma, 2);
        case kHomePosition:
            return scalar(u32(homing.home_position), 4);
        case kQuickStopOptionCode:
            return scalar(static_cast<std::uint16_t>(quick_stop_option), 2);
        case kMaxFollowingError:
            return scalar(max_following_error, 4);
        case kHomeOffset:
            return scalar(u32(homing.home_offset), 4);
        case kSoftwarePositionLimit:
            if (sub == 0) return r.answer(2, 1);
            if (sub == 1) return r.answer(u32(position_limit_min), 4);
            if (sub == 2) return r.answer(u32(position_limit_max), 4);
            return sdo::kAbortNoSubindex;
        case kHomingMethod:
            return scalar(static_cast<std::uint8_t>(homing.method), 1);
        case kHomingSpeeds:
            if (sub == 0) return r.answer(2, 1);
            if (sub == 1) return r.answer(homing.switch_search_rpm, 4);
            if (sub == 2) return r.answer(homing.zero_search_rpm, 4);
            return sdo::kAbortNoSubindex;
        case kHomingAcceleration:
            return scalar(homing.acceleration_rpm_s, 4);
        case kMotorData:
            switch (sub) {
                case 0:
                    return r.answer(5, 1);
                case 1:
                    return r.answer(motor.continuous_current_ma, 2);
                case 2:
                    return r.answer(motor.output_current_ma, 2);
                case 3:
                    return r.answer(motor.pole_pairs, 1);
                case 4:
                    return r.answer(motor.max_speed_rpm, 4);
                case 5:
                    return r.answer(motor.thermal_time_constant, 2);
                default:
                    return sdo::kAbortNoSubindex;
            }
        default:
            return sdo::kAbortNoObject;
    }
}

std::uint32_t Epos2ObjectDictionary::writeDevice(std::uint16_t index, std::uint8_t sub,
                                                 std::uint32_t value, int size) noexcept {
    // The sub-index exists (it reads), is writable and the length is the entry's.
    std::uint32_t current = 0;
    int width = 0;
    const std::uint32_t exists = readDevice(index, sub, current, width);
    if (exists != 0) return exists;
    if (sub == 0 &&
        (index == kIdentity || index == kVersion || index == kDigitalInputConfiguration ||
         index == kDigitalInputFunctionalities || index == kDigitalOutputFunctionalities ||
         index == kDigitalOutputConfiguration || index == kSoftwarePositionLimit ||
         index == kHomingSpeeds || index == kMotorData)) {
        return sdo::kAbortReadOnly;
    }
    if (index == kIdentity || index == kVersion ||
        (index == kDigitalInputFunctionalities && sub == 1)) {
        return sdo::kAbortReadOnly;
    }
    if (size != width) return sdo::kAbortLength;
    const auto u16 = static_cast<std::uint16_t>(value);
    const auto i32 = static_cast<std::int32_t>(value);
    switch (index) {
        case kDigitalInputConfiguration:
        case kDigitalOutputConfiguration:
            if (u16 > 15) return sdo::kAbortValueRange;
            if (index == kDigitalInputConfiguration) {
                inputs.function[sub - 1] = u16;
            } else {
                outputs.function[sub - 1] = u16;
            }
            return 0;
        case kDigitalInputFunctionalities:
            (sub == 2 ? inputs.mask : sub == 3 ? inputs.polarity : inputs.execution) = u16;
            return 0;
        case kDigitalOutputFunctionalities:
            (sub == 1 ? outputs.state : sub == 2 ? outputs.mask : outputs.polarity) = u16;
            return 0;
        case kCurrentThresholdForHoming:
            homing.current_threshold_ma = u16;
            return 0;
        case kHomePosition:
            homing.home_position = i32;
            return 0;
        case kQuickStopOptionCode:
            if (!validQuickStopOption(static_cast<std::int16_t>(u16))) return sdo::kAbortValueRange;
            quick_stop_option = static_cast<std::int16_t>(u16);
            return 0;
        case kMaxFollowingError:
            max_following_error = value;
            return 0;
        case kHomeOffset:
            homing.home_offset = i32;
            return 0;
        case kSoftwarePositionLimit:
            (sub == 1 ? position_limit_min : position_limit_max) = i32;
            return 0;
        case kHomingMethod: {
            const auto m = static_cast<std::int8_t>(value);
            if (!emulatedHomingMethod(m)) return sdo::kAbortValueRange;
            homing.method = m;
            return 0;
        }
        case kHomingSpeeds:
            if (value == 0) return sdo::kAbortValueRange;
            (sub == 1 ? homing.switch_search_rpm : homing.zero_search_rpm) = value;
            return 0;
        case kHomingAcceleration:
            if (value == 0) return sdo::kAbortValueRange;
            homing.acceleration_rpm_s = value;
            return 0;
        case kMotorData:
            switch (sub) {
                case 1:
                    motor.continuous_current_ma = u16;
                    return 0;
                case 2:
                    motor.output_current_ma = u16;
                    return 0;
                case 3:
                    if (value == 0) return sdo::kAbortValueRange;
                    motor.pole_pairs = static_cast<std::uint8_t>(value);
                    return 0;
                case 4:
                    motor.max_speed_rpm = value;
                    return 0;
                default:
                    motor.thermal_time_constant = u16;
                    return 0;
            }
        default:
            return sdo::kAbortNoObject;
    }
}

}  // namespace exo::hal::epos2
