#pragma once
// Telemetry chunk layouts 3 and 4 (described in telemetry_chunk_codec.h: 4 is 3 with the
// exercise's clock tau as one more column). Called through encodeTelemetryChunk /
// decodeTelemetryChunk; the options are for the benchmark, which measures what each step of
// the encoding buys (every variant decodes the same way).
#include <cstdint>
#include <span>
#include <vector>

#include "core/runtime/session_types.h"
#include "db/telemetry_column_coding.h"

namespace exo::db::v3 {

struct EncodeOptions {
    column::Choices choices;
    int zstd_level = 3;
    std::uint16_t layout = 4;  // 3: without the tau column
};

std::vector<std::uint8_t> encode(std::span<const TelemetrySample> samples,
                                 const EncodeOptions& options = {});
// `blob` has a version 3 or 4 header (checked by the caller); layout 3 reads back tau as NaN
// (not stored). Throws DbError when corrupt.
std::vector<TelemetrySample> decode(std::span<const std::uint8_t> blob);

}  // namespace exo::db::v3
