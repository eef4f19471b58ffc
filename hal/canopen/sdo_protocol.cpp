#include "hal/canopen/sdo_protocol.h"

namespace exo::hal::canopen::sdo {

const char* abortCodeText(std::uint32_t code) noexcept {
    switch (code) {
        case 0x05030000:
            return "toggle bit not alternated";
        case 0x05040000:
            return "SDO protocol timed out";
        case 0x05040001:
            return "client/server command specifier not valid or unknown";
        case 0x05040005:
            return "out of memory";
        case 0x06010000:
            return "unsupported access to an object";
        case 0x06010001:
            return "attempt to read a write-only object";
        case 0x06010002:
            return "attempt to write a read-only object";
        case 0x06020000:
            return "object does not exist in the object dictionary";
        case 0x06040041:
            return "object cannot be mapped to the PDO";
        case 0x06040042:
            return "the number and length of the objects to be mapped would exceed PDO length";
        case 0x06040043:
            return "general parameter incompatibility";
        case 0x06060000:
            return "access failed due to a hardware error";
        case 0x06070010:
            return "data type does not match, length of service parameter does not match";
        case 0x06070012:
            return "data type does not match, length of service parameter too high";
        case 0x06070013:
            return "data type does not match, length of service parameter too low";
        case 0x06090011:
            return "sub-index does not exist";
        case 0x06090030:
            return "value range of parameter exceeded";
        case 0x06090031:
            return "value of parameter written too high";
        case 0x06090032:
            return "value of parameter written too low";
        case 0x08000000:
            return "general error";
        case 0x08000020:
            return "data cannot be transferred or stored to the application";
        case 0x08000021:
            return "data cannot be transferred because of local control";
        case 0x08000022:
            return "data cannot be transferred because of the present device state";
        default:
            return "unknown abort code";
    }
}

CanFrame makeFrame(std::uint32_t cob_id, std::uint8_t command, std::uint16_t index,
                   std::uint8_t subindex, std::uint32_t data) noexcept {
    CanFrame f;
    f.id = cob_id;
    f.dlc = 8;
    f.data[0] = command;
    f.data[1] = static_cast<std::uint8_t>(index);
    f.data[2] = static_cast<std::uint8_t>(index >> 8);
    f.data[3] = subindex;
    for (int b = 0; b < 4; ++b) f.data[4 + b] = static_cast<std::uint8_t>(data >> (8 * b));
    return f;
}

namespace {

std::uint32_t packBytes(const std::uint8_t* bytes, int size) noexcept {
    std::uint32_t word = 0;
    for (int b = 0; b < size; ++b) word |= std::uint32_t{bytes[b]} << (8 * b);
    return word;
}

// Segment frames: byte 0 is the command, bytes 1..7 the data.
CanFrame segmentFrame(std::uint32_t cob_id, std::uint8_t command, const std::uint8_t* bytes,
                      int size) noexcept {
    CanFrame f;
    f.id = cob_id;
    f.dlc = 8;
    f.data[0] = command;
    for (int b = 0; b < size; ++b) f.data[1 + b] = bytes[b];
    return f;
}

std::uint8_t segmentCommand(std::uint8_t specifier, bool toggle, int size, bool last) noexcept {
    return static_cast<std::uint8_t>((specifier << 5) | (toggle ? 0x10 : 0) | ((7 - size) << 1) |
                                     (last ? 1 : 0));
}

}  // namespace

CanFrame expeditedDownload(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex,
                           const std::uint8_t* bytes, int size) noexcept {
    const auto command =
        static_cast<std::uint8_t>((kCcsInitiateDownload << 5) | ((4 - size) << 2) | 0x03);
    return makeFrame(cob_id, command, index, subindex, packBytes(bytes, size));
}

CanFrame segmentedDownloadInitiate(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex,
                                   std::uint32_t size) noexcept {
    return makeFrame(cob_id, (kCcsInitiateDownload << 5) | 0x01, index, subindex, size);
}

CanFrame downloadSegment(std::uint32_t cob_id, bool toggle, const std::uint8_t* bytes, int size,
                         bool last) noexcept {
    return segmentFrame(cob_id, segmentCommand(kCcsDownloadSegment, toggle, size, last), bytes,
                        size);
}

CanFrame uploadInitiate(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex) noexcept {
    return makeFrame(cob_id, kCcsInitiateUpload << 5, index, subindex, 0);
}

CanFrame uploadSegmentRequest(std::uint32_t cob_id, bool toggle) noexcept {
    return segmentFrame(cob_id,
                        static_cast<std::uint8_t>((kCcsUploadSegment << 5) | (toggle ? 0x10 : 0)),
                        nullptr, 0);
}

CanFrame abortFrame(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex,
                    std::uint32_t code) noexcept {
    return makeFrame(cob_id, kAbort << 5, index, subindex, code);
}

CanFrame downloadInitiateResponse(std::uint32_t cob_id, std::uint16_t index,
                                  std::uint8_t subindex) noexcept {
    return makeFrame(cob_id, kScsInitiateDownload << 5, index, subindex, 0);
}

CanFrame downloadSegmentResponse(std::uint32_t cob_id, bool toggle) noexcept {
    return segmentFrame(cob_id,
                        static_cast<std::uint8_t>((kScsDownloadSegment << 5) | (toggle ? 0x10 : 0)),
                        nullptr, 0);
}

CanFrame expeditedUploadResponse(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex,
                                 const std::uint8_t* bytes, int size) noexcept {
    const auto command =
        static_cast<std::uint8_t>((kScsInitiateUpload << 5) | ((4 - size) << 2) | 0x03);
    return makeFrame(cob_id, command, index, subindex, packBytes(bytes, size));
}

CanFrame segmentedUploadResponse(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex,
                                 std::uint32_t size) noexcept {
    return makeFrame(cob_id, (kScsInitiateUpload << 5) | 0x01, index, subindex, size);
}

CanFrame uploadSegment(std::uint32_t cob_id, bool toggle, const std::uint8_t* bytes, int size,
                       bool last) noexcept {
    return segmentFrame(cob_id, segmentCommand(kScsUploadSegment, toggle, size, last), bytes, size);
}

}  // namespace exo::hal::canopen::sdo
