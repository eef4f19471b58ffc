#pragma once
// One chunk of the 1 kHz log (about a second of TelemetrySamples) as a BLOB, little-endian,
// field by field (never raw struct memory). Every layout starts with the same header:
//   header, 16 bytes: "EXTC" | u16 layout version | u8 P | u8 0 | u32 n | u32 m
// P = the largest parameter_count in the chunk; parameters past a sample's count read back
// as 0. Any change of a layout takes a new version number; old ones stay readable.
//
// Layout 3 (written now; telemetry_chunk_v3.cpp): a zstd frame of m bytes when decompressed,
// the n samples column by column, each 64-bit column coded on its own (the coding that needs
// the fewest bits, telemetry_column_coding.h: raw, d-th difference, XOR with the previous
// value, XOR with a prediction from other columns, or integers times or over a scale) and byte-
// shuffled, in this order:
//     cycle u64 | t | q_1 q_2 dq_1 dq_2 q_des_1 q_des_2 dq_des_1 dq_des_2
//     u_model_1 u_model_2 u_robust_1 u_robust_2 u_cmd_1 u_cmd_2 u_1 u_2 u_meas_1 u_meas_2
//     s_norm w_norm parameter_1 .. parameter_P  (f64 bits each)
//   then, byte-shuffled, uncoded: parameter_count u8 | state u8 (any value) | flags u32.
//   A chunk decodes from its own bytes alone.
// Layouts 1 and 2 (read only): a zlib (RFC 1950) stream of m bytes when inflated, the
// columns byte-shuffled in this order:
//     cycle u64 | t f64 | q_1 q_2 dq_1 dq_2 q_des_1 q_des_2 dq_des_1 dq_des_2
//     u_1 u_2 u_cmd_1 u_cmd_2 u_model_1 u_model_2 u_robust_1 u_robust_2
//     [u_meas_1 u_meas_2, version 2] s_norm w_norm  (f64 each)
//     parameter_count u8 | parameter_1 .. parameter_P f64 | state u8 | flags u32
#include <cstdint>
#include <span>
#include <vector>

#include "core/runtime/session_types.h"

namespace exo::db {

inline constexpr std::uint16_t kTelemetryLayoutVersion = 3;

// `layout_version` other than the current one: for tests and benchmarks of the old layouts.
std::vector<std::uint8_t> encodeTelemetryChunk(
    std::span<const TelemetrySample> samples,
    std::uint16_t layout_version = kTelemetryLayoutVersion);
// Any layout from 1 to kTelemetryLayoutVersion. Throws DbError when the blob is truncated,
// corrupt, or of another layout version (the caller adds which chunk it was).
std::vector<TelemetrySample> decodeTelemetryChunk(std::span<const std::uint8_t> blob);

// Whether two samples hold the same bits in every field the log stores (NaN payloads and
// the sign of zero included; not the statusword, which it does not store).
bool sameStoredBits(const TelemetrySample& a, const TelemetrySample& b);

}  // namespace exo::db
