#pragma once
// One chunk of the 1 kHz log (about a second of TelemetrySamples) as a BLOB.
// Layout version 2 (version 1, without u_meas, still reads), little-endian, field by field (never
// raw struct memory):
//   header, 16 bytes: "EXTC" | u16 layout version | u8 P | u8 0 | u32 n | u32 m
//   then a zlib (RFC 1950) stream of m bytes when inflated: the n samples column by
//   column, each column's values byte-shuffled (all first bytes, then all second
//   bytes...: smooth signals then compress well):
//     cycle u64 | t f64 | q_1 q_2 dq_1 dq_2 q_des_1 q_des_2 dq_des_1 dq_des_2
//     u_1 u_2 u_cmd_1 u_cmd_2 u_model_1 u_model_2 u_robust_1 u_robust_2
//     [u_meas_1 u_meas_2, version 2] s_norm w_norm  (f64 each)
//     parameter_count u8 | parameter_1 .. parameter_P f64 | state u8 | flags u32
//   P = the largest parameter_count in the chunk; parameters past a sample's count
//   read back as 0. Any change of this layout takes a new version number.
#include <cstdint>
#include <span>
#include <vector>

#include "core/runtime/session_types.h"

namespace exo::db {

inline constexpr std::uint16_t kTelemetryLayoutVersion = 2;

std::vector<std::uint8_t> encodeTelemetryChunk(std::span<const TelemetrySample> samples);
// Throws DbError when the blob is truncated, corrupt, or of another layout version.
std::vector<TelemetrySample> decodeTelemetryChunk(std::span<const std::uint8_t> blob);

}  // namespace exo::db
