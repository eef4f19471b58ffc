#include "hal/canopen/emcy.h"

#include "hal/canopen/cob_id.h"

namespace exo::hal::canopen {

std::optional<EmcyMessage> decodeEmcy(const CanFrame& frame) noexcept {
    if (frame.dlc != 8 || frame.rtr) return std::nullopt;
    EmcyMessage m;
    m.node = nodeOf(frame.id);
    m.error_code = static_cast<std::uint16_t>(frame.data[0] | (frame.data[1] << 8));
    m.error_register = frame.data[2];
    for (int i = 0; i < 5; ++i) m.vendor[i] = frame.data[3 + i];
    return m;
}

CanFrame encodeEmcy(int node, std::uint16_t error_code, std::uint8_t error_register) noexcept {
    CanFrame f;
    f.id = emcyId(node);
    f.dlc = 8;
    f.data[0] = static_cast<std::uint8_t>(error_code);
    f.data[1] = static_cast<std::uint8_t>(error_code >> 8);
    f.data[2] = error_register;
    return f;
}

const char* emcyErrorText(std::uint16_t code) noexcept {
    switch (code) {
        case 0x0000:
            return "no error / error reset";
        case 0x1000:
            return "generic error";
        case 0x2310:
            return "over-current";
        case 0x2320:
            return "power stage short circuit";
        case 0x3210:
            return "over-voltage";
        case 0x3220:
            return "under-voltage";
        case 0x4210:
            return "excess temperature";
        case 0x5113:
            return "supply voltage (+5 V) too low";
        case 0x6100:
            return "internal software error";
        case 0x6320:
            return "software parameter error";
        case 0x7320:
            return "position sensor error";
        case 0x8110:
            return "CAN overrun (objects lost)";
        case 0x8111:
            return "CAN overrun";
        case 0x8120:
            return "CAN in error passive mode";
        case 0x8130:
            return "heartbeat / life guard error";
        case 0x8140:
            return "CAN recovered from bus-off";
        case 0x8150:
            return "CAN-ID collision";
        case 0x81FD:
            return "CAN bus turned off";
        case 0x8210:
            return "PDO not processed due to length error";
        case 0x8220:
            return "PDO length exceeded";
        case 0x8611:
            return "following error";
        case 0xFF01:
            return "hall sensor error";
        case 0xFF02:
            return "index processing error";
        case 0xFF03:
            return "encoder resolution error";
        case 0xFF04:
            return "hall sensor not found";
        case 0xFF06:
            return "negative limit switch";
        case 0xFF07:
            return "positive limit switch";
        case 0xFF08:
            return "hall angle detection error";
        case 0xFF0B:
            return "maximal following error (velocity)";
        default:
            break;
    }
    switch (code >> 8) {
        case 0x10:
            return "generic error";
        case 0x20:
        case 0x21:
        case 0x22:
        case 0x23:
            return "current error";
        case 0x30:
        case 0x31:
        case 0x32:
        case 0x33:
            return "voltage error";
        case 0x40:
        case 0x41:
        case 0x42:
            return "temperature error";
        case 0x50:
            return "device hardware error";
        case 0x60:
        case 0x61:
        case 0x62:
        case 0x63:
            return "device software error";
        case 0x70:
        case 0x71:
        case 0x73:
            return "additional modules error";
        case 0x80:
        case 0x81:
        case 0x82:
            return "monitoring / communication error";
        case 0x86:
            return "control error";
        case 0x90:
            return "external error";
        case 0xFF:
            return "device-specific error";
        default:
            return "unknown error code";
    }
}

}  // namespace exo::hal::canopen
