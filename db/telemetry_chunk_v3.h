#pragma once
// Telemetry chunk layout 3 (the layout is described in telemetry_chunk_codec.h). Called
// through encodeTelemetryChunk / decodeTelemetryChunk; the options are for the benchmark,
// which measures what each step of the encoding buys (every variant decodes the same way).
#include <cstdint>
#include <span>
#include <vector>

#include "core/runtime/session_types.h"
#include "db/telemetry_column_coding.h"

namespace exo::db::v3 {

struct EncodeOptions {
    column::Choices choices;
    int zstd_level = 3;
};

std::vector<std::uint8_t> encode(std::span<const TelemetrySample> samples,
                                 const EncodeOptions& options = {});
// `blob` has a version 3 header (checked by the caller). Throws DbError when corrupt.
std::vector<TelemetrySample> decode(std::span<const std::uint8_t> blob);

}  // namespace exo::db::v3
