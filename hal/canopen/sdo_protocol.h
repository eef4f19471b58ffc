#pragma once
// SDO frames (CiA 301 section 7.2.4): command specifiers and the builders both the
// client (master) and the server (drive emulator) use. An SDO frame is always 8 bytes:
// byte 0 command, bytes 1-2 index (LE), byte 3 subindex, bytes 4-7 data or size.
#include <cstdint>

#include "hal/can/can_frame.h"

namespace exo::hal::canopen::sdo {

// Client -> server (byte 0, upper 3 bits).
inline constexpr std::uint8_t kCcsDownloadSegment = 0;
inline constexpr std::uint8_t kCcsInitiateDownload = 1;
inline constexpr std::uint8_t kCcsInitiateUpload = 2;
inline constexpr std::uint8_t kCcsUploadSegment = 3;
// Server -> client.
inline constexpr std::uint8_t kScsUploadSegment = 0;
inline constexpr std::uint8_t kScsDownloadSegment = 1;
inline constexpr std::uint8_t kScsInitiateUpload = 2;
inline constexpr std::uint8_t kScsInitiateDownload = 3;
inline constexpr std::uint8_t kAbort = 4;  // both directions

// Common abort codes.
inline constexpr std::uint32_t kAbortToggle = 0x05030000;
inline constexpr std::uint32_t kAbortTimeout = 0x05040000;
inline constexpr std::uint32_t kAbortCommand = 0x05040001;
inline constexpr std::uint32_t kAbortUnsupported = 0x06010000;
inline constexpr std::uint32_t kAbortWriteOnly = 0x06010001;
inline constexpr std::uint32_t kAbortReadOnly = 0x06010002;
inline constexpr std::uint32_t kAbortNoObject = 0x06020000;
inline constexpr std::uint32_t kAbortNotMappable = 0x06040041;
inline constexpr std::uint32_t kAbortMappingTooLong = 0x06040042;
inline constexpr std::uint32_t kAbortLength = 0x06070010;
inline constexpr std::uint32_t kAbortNoSubindex = 0x06090011;
inline constexpr std::uint32_t kAbortValueRange = 0x06090030;
inline constexpr std::uint32_t kAbortGeneral = 0x08000000;
inline constexpr std::uint32_t kAbortDeviceState = 0x08000022;

// Text of an abort code ("object does not exist in the object dictionary").
const char* abortCodeText(std::uint32_t code) noexcept;

inline std::uint8_t commandSpecifier(const CanFrame& f) noexcept { return f.data[0] >> 5; }
inline std::uint16_t indexOf(const CanFrame& f) noexcept {
    return static_cast<std::uint16_t>(f.data[1] | (f.data[2] << 8));
}
inline std::uint8_t subindexOf(const CanFrame& f) noexcept { return f.data[3]; }
inline std::uint32_t dataWord(const CanFrame& f) noexcept {
    return std::uint32_t{f.data[4]} | (std::uint32_t{f.data[5]} << 8) |
           (std::uint32_t{f.data[6]} << 16) | (std::uint32_t{f.data[7]} << 24);
}

// An 8-byte frame addressed to `cob_id` with command byte, index, subindex, data word.
CanFrame makeFrame(std::uint32_t cob_id, std::uint8_t command, std::uint16_t index,
                   std::uint8_t subindex, std::uint32_t data) noexcept;

// Client requests.
// Expedited download of 1..4 bytes.
CanFrame expeditedDownload(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex,
                           const std::uint8_t* bytes, int size) noexcept;
// Initiate of a segmented download announcing `size` bytes.
CanFrame segmentedDownloadInitiate(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex,
                                   std::uint32_t size) noexcept;
// One segment of up to 7 bytes; `last` marks the final one.
CanFrame downloadSegment(std::uint32_t cob_id, bool toggle, const std::uint8_t* bytes, int size,
                         bool last) noexcept;
CanFrame uploadInitiate(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex) noexcept;
CanFrame uploadSegmentRequest(std::uint32_t cob_id, bool toggle) noexcept;
CanFrame abortFrame(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex,
                    std::uint32_t code) noexcept;

// Server responses.
CanFrame downloadInitiateResponse(std::uint32_t cob_id, std::uint16_t index,
                                  std::uint8_t subindex) noexcept;
CanFrame downloadSegmentResponse(std::uint32_t cob_id, bool toggle) noexcept;
CanFrame expeditedUploadResponse(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex,
                                 const std::uint8_t* bytes, int size) noexcept;
CanFrame segmentedUploadResponse(std::uint32_t cob_id, std::uint16_t index, std::uint8_t subindex,
                                 std::uint32_t size) noexcept;
CanFrame uploadSegment(std::uint32_t cob_id, bool toggle, const std::uint8_t* bytes, int size,
                       bool last) noexcept;

}  // namespace exo::hal::canopen::sdo
