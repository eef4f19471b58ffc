// Layout 3 (db/telemetry_chunk_v3.h): every stored field back bit for bit, whatever the
// values (random bits, NaN payloads, infinities, -0, denormals, parameter counts changing
// inside the chunk, states this build does not know), and a damaged chunk refused.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "db/db_error.h"
#include "db/telemetry_chunk_codec.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

// Every double field of a sample, in one list (to fill or damage them alike).
std::vector<double*> doublesOf(TelemetrySample& s) {
    std::vector<double*> out = {&s.t, &s.s_norm, &s.w_norm};
    for (Vec2* v :
         {&s.q, &s.dq, &s.q_des, &s.dq_des, &s.u, &s.u_cmd, &s.u_model, &s.u_robust, &s.u_meas}) {
        out.push_back(&(*v)[0]);
        out.push_back(&(*v)[1]);
    }
    for (double& p : s.parameters) out.push_back(&p);
    return out;
}

// What the log keeps of a sample: parameters past its count are not stored (read back 0).
TelemetrySample stored(TelemetrySample s) {
    for (std::size_t p = s.parameter_count; p < s.parameters.size(); ++p) s.parameters[p] = 0.0;
    return s;
}

void expectRoundTrip(const std::vector<TelemetrySample>& in) {
    const auto out = decodeTelemetryChunk(encodeTelemetryChunk(in));
    ASSERT_EQ(out.size(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        ASSERT_TRUE(sameStoredBits(stored(in[i]), out[i])) << "sample " << i;
    }
}

// verifies: RC-33
TEST(TelemetryChunkV3, RandomBitsRoundTrip) {
    std::mt19937_64 rng(19);
    std::vector<TelemetrySample> in(1000);
    for (auto& s : in) {
        s.cycle = rng();
        for (double* d : doublesOf(s)) *d = std::bit_cast<double>(rng());
        s.parameter_count = static_cast<std::uint8_t>(rng() % (kMaxLoggedParameters + 1));
        s.state = static_cast<SessionState>(rng() & 0xff);  // a newer build's states too
        s.flags = static_cast<std::uint32_t>(rng());
    }
    expectRoundTrip(in);
}

TEST(TelemetryChunkV3, SpecialValuesInSmoothSignalsRoundTrip) {
    std::vector<TelemetrySample> in;
    for (std::uint64_t k = 0; k < 1000; ++k) in.push_back(test::sampleAt(k + 123456));
    const double specials[] = {std::numeric_limits<double>::quiet_NaN(),
                               -std::numeric_limits<double>::quiet_NaN(),
                               std::bit_cast<double>(std::uint64_t{0x7ff0000000000bad}),  // payload
                               std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity(),
                               -0.0,
                               0.0,
                               std::numeric_limits<double>::denorm_min(),
                               -std::numeric_limits<double>::max()};
    std::size_t which = 0;
    for (std::size_t i = 3; i < in.size(); i += 37) {
        auto fields = doublesOf(in[i]);
        *fields[i % fields.size()] = specials[which++ % std::size(specials)];
        *fields[(i * 7) % fields.size()] = specials[which++ % std::size(specials)];
    }
    // The parameter count changes inside the chunk: 8, then 2, then 14, then 0.
    for (std::size_t i = 0; i < in.size(); ++i) {
        in[i].parameter_count = i < 250 ? 8 : i < 500 ? 2 : i < 750 ? 14 : 0;
        for (int p = 8; p < 14; ++p) in[i].parameters[p] = std::cos(0.01 * double(i) * p);
    }
    in[10].state = static_cast<SessionState>(8);  // the approach phase the lead adds, say
    in[20].cycle = in[19].cycle;                  // a repeated and a skipped cycle
    in[30].cycle += 5;
    in[40].t = in[39].t;
    expectRoundTrip(in);
}

// Readings of an encoder, as the simulator scales them (counts times the resolution) and as
// the drives' are (counts over counts per radian; velocity the same way), -0 and +0 among
// them; then one value off the grid: the column takes another coding, still exact.
TEST(TelemetryChunkV3, QuantizedColumnsRoundTripAndFallBack) {
    const double counts_per_radian = 200000.0 / (2.0 * 3.141592653589793);
    for (const bool divided : {false, true}) {
        SCOPED_TRACE(divided ? "counts / counts per radian" : "counts * resolution");
        const double resolution = 1.0 / counts_per_radian;
        std::vector<TelemetrySample> in;
        for (std::uint64_t k = 0; k < 1000; ++k) {
            TelemetrySample s = test::sampleAt(k);
            for (int j = 0; j < kJoints; ++j) {
                const double q = 0.3 * std::sin(0.004 * double(k) + j) - 0.05;
                const double counts = std::round(q / resolution);  // -0.0 where q rounds to it
                s.q[j] = divided ? counts / counts_per_radian : counts * resolution;
                s.dq[j] = std::round(1000.0 * std::cos(0.004 * double(k) + j)) / 9.549296585513721;
            }
            in.push_back(s);
        }
        in[500].q[0] = -0.0;
        in[501].q[0] = 0.0;
        expectRoundTrip(in);
        const std::size_t on_grid = encodeTelemetryChunk(in).size();
        in[700].q[1] = std::nextafter(in[700].q[1], 1.0);
        expectRoundTrip(in);
        // The integers save more than a byte a sample in that column.
        EXPECT_LT(on_grid + in.size(), encodeTelemetryChunk(in).size());
    }
}

TEST(TelemetryChunkV3, EmptyAndSingleSampleChunks) {
    expectRoundTrip({});
    expectRoundTrip({test::sampleAt(42)});
}

// Cut off anywhere: refused. Any bit flipped: never read back as other values.
// verifies: RC-33
TEST(TelemetryChunkV3, DamagedChunksAreRefused) {
    std::vector<TelemetrySample> in;
    for (std::uint64_t k = 0; k < 100; ++k) in.push_back(test::sampleAt(k));
    const auto blob = encodeTelemetryChunk(in);
    for (std::size_t size = 0; size < blob.size(); ++size) {
        EXPECT_THROW(decodeTelemetryChunk(std::span(blob.data(), size)), DbError) << size;
    }
    // A flipped bit either is refused or is one zstd ignores (an unused header bit, stream
    // padding): the frame's checksum then proves the samples the same.
    int refused = 0;
    for (std::size_t at = 0; at < blob.size(); ++at) {
        auto damaged = blob;
        damaged[at] ^= static_cast<std::uint8_t>(1u << (at % 8));
        try {
            const auto out = decodeTelemetryChunk(damaged);
            ASSERT_EQ(out.size(), in.size()) << "byte " << at;
            for (std::size_t i = 0; i < in.size(); ++i) {
                ASSERT_TRUE(sameStoredBits(in[i], out[i])) << "byte " << at << " sample " << i;
            }
        } catch (const DbError&) {
            ++refused;
        }
    }
    EXPECT_GT(refused, static_cast<int>(blob.size() * 9 / 10));
}

}  // namespace
}  // namespace exo::db
