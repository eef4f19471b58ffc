#pragma once
// A blocking SDO client (expedited and segmented transfers) for start-up and
// diagnostics, never for the control loop: it allocates and throws. Frames other than
// the server's SDO responses that arrive meanwhile are ignored. The timeout runs on the
// bus's clock.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "hal/can/can_bus.h"

namespace exo::hal::canopen {

// An SDO transfer failed; abortCode() is 0 for transport errors.
class SdoError : public std::runtime_error {
  public:
    SdoError(const std::string& what, std::uint32_t abort_code)
        : std::runtime_error(what), abort_code_(abort_code) {}
    std::uint32_t abortCode() const noexcept { return abort_code_; }

  private:
    std::uint32_t abort_code_;
};

class SdoClient {
  public:
    SdoClient(CanBus& bus, int node, double timeout_s = 0.1);

    void download(std::uint16_t index, std::uint8_t subindex, std::span<const std::uint8_t> data);
    std::vector<std::uint8_t> upload(std::uint16_t index, std::uint8_t subindex);

    void writeU8(std::uint16_t index, std::uint8_t subindex, std::uint8_t value);
    void writeU16(std::uint16_t index, std::uint8_t subindex, std::uint16_t value);
    void writeU32(std::uint16_t index, std::uint8_t subindex, std::uint32_t value);
    void writeI8(std::uint16_t index, std::uint8_t subindex, std::int8_t value);
    // The value, checked to be exactly `bytes` long (1, 2 or 4), little-endian.
    std::uint32_t readUnsigned(std::uint16_t index, std::uint8_t subindex, int bytes);
    std::string readString(std::uint16_t index, std::uint8_t subindex);

    int node() const noexcept { return node_; }

  private:
    CanFrame exchange(const CanFrame& request, std::uint16_t index, std::uint8_t subindex);
    [[noreturn]] void fail(std::uint16_t index, std::uint8_t subindex, const std::string& why,
                           std::uint32_t abort_code) const;

    CanBus& bus_;
    int node_;
    double timeout_s_;
};

}  // namespace exo::hal::canopen
