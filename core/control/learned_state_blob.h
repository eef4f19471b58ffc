#pragma once
// The on-disk form of a controller's learned state, shared by every controller kind:
//   "EXOW" | u16 format version | u8 kind length, kind | u8 joints |
//   u8 shape count, u32 shape[] | u32 value count, f64 values[] | u32 CRC-32
// little-endian throughout. The shape's meaning belongs to the kind (NN-ITSM: the
// hidden sizes of M, C, G, D). Values are copied bit for bit.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace exo {

inline constexpr std::uint16_t kLearnedStateFormatVersion = 1;

struct LearnedState {
    std::string kind;
    std::uint8_t joints = 0;
    std::vector<std::uint32_t> shape;
    std::vector<double> values;
};

class LearnedStateError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

std::vector<std::uint8_t> encodeLearnedState(const LearnedState& state);
// Throws LearnedStateError when the blob is truncated, corrupt, or of another format.
LearnedState decodeLearnedState(std::span<const std::uint8_t> blob);

}  // namespace exo
