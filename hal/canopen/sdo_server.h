#pragma once
// The server side of SDO (used by the drive emulator): expedited download/upload and
// segmented upload over an object dictionary; segmented download is refused with an
// abort (no object we emulate is longer than 4 bytes and writable). Real-time safe.
#include <array>
#include <cstdint>

#include "hal/can/can_frame.h"

namespace exo::hal::canopen {

class ObjectAccess {
  public:
    virtual ~ObjectAccess() = default;
    // Both return 0 or an SDO abort code. read(): up to 64 bytes into `bytes`.
    virtual std::uint32_t read(std::uint16_t index, std::uint8_t subindex, std::uint8_t* bytes,
                               int& size) noexcept = 0;
    virtual std::uint32_t write(std::uint16_t index, std::uint8_t subindex,
                                const std::uint8_t* bytes, int size) noexcept = 0;
};

class SdoServer {
  public:
    SdoServer(int node, ObjectAccess& objects) : node_(node), objects_(objects) {}

    // The response to a request frame (addressed to 0x600 + node); false when the
    // frame is not an SDO request for this node.
    bool handle(const CanFrame& request, CanFrame& response) noexcept;
    // Forgets a transfer in progress (the device was reset).
    void reset() noexcept {
        upload_size_ = 0;
        upload_offset_ = -1;
        toggle_ = false;
    }

  private:
    int node_;
    ObjectAccess& objects_;
    // Segmented upload in progress.
    std::array<std::uint8_t, 64> upload_{};
    int upload_size_ = 0;
    int upload_offset_ = -1;  // -1: none
    bool toggle_ = false;
    std::uint16_t index_ = 0;
    std::uint8_t subindex_ = 0;
};

}  // namespace exo::hal::canopen
