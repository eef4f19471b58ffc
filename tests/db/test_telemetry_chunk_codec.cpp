#include <gtest/gtest.h>

#include "db/db_error.h"
#include "db/telemetry_chunk_codec.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

std::vector<TelemetrySample> samples(std::size_t n, std::uint64_t first = 0) {
    std::vector<TelemetrySample> out;
    for (std::size_t k = 0; k < n; ++k) out.push_back(test::sampleAt(first + k));
    return out;
}

// verifies: RC-33
TEST(TelemetryChunkCodec, RoundTripIsExactSampleForSample) {
    auto in = samples(1000, 5000);
    in[3].parameter_count = 2;  // fewer parameters than the others
    in[4].state = SessionState::Aborted;
    in[4].flags = 0xffffffffu;
    const auto blob = encodeTelemetryChunk(in);
    const auto out = decodeTelemetryChunk(blob);
    ASSERT_EQ(out.size(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i) test::expectSameSample(in[i], out[i]);
    EXPECT_EQ(out[3].parameters[2], 0.0);  // past its count: zero, not another sample's value
}

// Layouts 1 and 2 are still read (written here as an older build wrote them); 1 had no u_meas.
TEST(TelemetryChunkCodec, OlderLayoutsStillRead) {
    const auto in = samples(500, 70);
    for (std::uint16_t layout : {std::uint16_t{1}, std::uint16_t{2}}) {
        const auto blob = encodeTelemetryChunk(in, layout);
        EXPECT_EQ(blob[4], layout);
        const auto out = decodeTelemetryChunk(blob);
        ASSERT_EQ(out.size(), in.size());
        for (std::size_t i = 0; i < in.size(); ++i) {
            TelemetrySample expected = in[i];
            if (layout == 1) expected.u_meas = Vec2::Zero();
            EXPECT_TRUE(sameStoredBits(expected, out[i])) << "layout " << layout << " sample " << i;
        }
    }
}

TEST(TelemetryChunkCodec, HeaderIsDocumentedLittleEndian) {
    const auto blob = encodeTelemetryChunk(samples(3));
    ASSERT_GE(blob.size(), 16u);
    EXPECT_EQ(std::string(blob.begin(), blob.begin() + 4), "EXTC");
    EXPECT_EQ(blob[4] | (blob[5] << 8), kTelemetryLayoutVersion);
    EXPECT_EQ(blob[6], 8);  // parameter columns
    EXPECT_EQ(blob[8], 3);  // samples
}

// verifies: RC-33
TEST(TelemetryChunkCodec, ForeignTruncatedOrNewerBlobsAreRefused) {
    auto blob = encodeTelemetryChunk(samples(100));
    auto newer = blob;
    newer[4] = static_cast<std::uint8_t>(kTelemetryLayoutVersion + 1);
    EXPECT_THROW(
        {
            try {
                decodeTelemetryChunk(newer);
            } catch (const DbError& e) {
                EXPECT_NE(std::string(e.what()).find("layout version 4 is not supported"),
                          std::string::npos);
                throw;
            }
        },
        DbError);
    auto truncated = blob;
    truncated.resize(blob.size() / 2);
    EXPECT_THROW(decodeTelemetryChunk(truncated), DbError);
    auto corrupt = blob;
    corrupt[20] ^= 0xff;
    EXPECT_THROW(decodeTelemetryChunk(corrupt), DbError);
    const std::vector<std::uint8_t> foreign = {'E', 'X', 'O', 'W', 1, 0};
    EXPECT_THROW(decodeTelemetryChunk(foreign), DbError);
}

}  // namespace
}  // namespace exo::db
