#pragma once
// A PDO's mapping (CiA 301 objects 0x1600.. / 0x1A00..): which object dictionary
// entries, in which order, fill the frame's bytes (little-endian). Encoding and
// decoding are real-time safe; values travel as raw unsigned bits, signedness is the
// caller's (see asSigned).
#include <array>
#include <cstdint>

#include "hal/can/can_frame.h"

namespace exo::hal::canopen {

struct PdoEntry {
    std::uint16_t index = 0;
    std::uint8_t subindex = 0;
    std::uint8_t bits = 0;  // 8, 16 or 32

    // The 32-bit word written to a mapping object: index << 16 | subindex << 8 | bits.
    constexpr std::uint32_t mappingWord() const {
        return (std::uint32_t{index} << 16) | (std::uint32_t{subindex} << 8) | bits;
    }
    static constexpr PdoEntry fromMappingWord(std::uint32_t word) {
        return {static_cast<std::uint16_t>(word >> 16), static_cast<std::uint8_t>(word >> 8),
                static_cast<std::uint8_t>(word)};
    }
    bool operator==(const PdoEntry&) const = default;
};

class PdoMapping {
  public:
    static constexpr int kMaxEntries = 8;

    PdoMapping() = default;
    PdoMapping(std::initializer_list<PdoEntry> entries);

    // False when the entry does not fit (more than 8 entries or 64 bits, or a size
    // other than 8/16/32 bits).
    bool add(PdoEntry entry) noexcept;
    void clear() noexcept { count_ = 0; }
    int size() const noexcept { return count_; }
    const PdoEntry& entry(int i) const noexcept { return entries_[i]; }
    int byteLength() const noexcept;

    // values[i] is the raw value of entry i.
    CanFrame encode(std::uint32_t cob_id, const std::uint32_t* values) const noexcept;
    // False (values untouched) when the frame's length differs from the mapping's.
    bool decode(const CanFrame& frame, std::uint32_t* values) const noexcept;

  private:
    std::array<PdoEntry, kMaxEntries> entries_{};
    int count_ = 0;
};

// The raw bits of a `bits`-wide field read as two's complement.
constexpr std::int32_t asSigned(std::uint32_t raw, int bits) {
    if (bits >= 32) return static_cast<std::int32_t>(raw);
    const std::uint32_t sign = 1u << (bits - 1);
    const std::uint32_t value = raw & ((1u << bits) - 1u);
    return static_cast<std::int32_t>(value ^ sign) - static_cast<std::int32_t>(sign);
}
constexpr std::uint32_t asRaw(std::int32_t value, int bits) {
    const std::uint32_t raw = static_cast<std::uint32_t>(value);
    return bits >= 32 ? raw : raw & ((1u << bits) - 1u);
}

}  // namespace exo::hal::canopen
