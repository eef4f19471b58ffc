#include "db/telemetry_chunk_v3.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <memory>

#include <fmt/format.h>
#include <zstd.h>

#include "db/db_error.h"

namespace exo::db::v3 {
namespace {

constexpr char kMagic[4] = {'E', 'X', 'T', 'C'};
constexpr std::uint16_t kVersion = 3;
constexpr std::size_t kHeaderSize = 16;
constexpr std::uint32_t kMaxSamples = 1u << 24;  // far above a chunk's; bounds a corrupt count

// The 64-bit columns in stream order: a column's hints come from columns before it.
enum Column : int {
    kCycle,
    kT,
    kQ,  // q_1 q_2, then each Vec2 in the order below, two columns each
    kDq = kQ + 2,
    kQDes = kDq + 2,
    kDqDes = kQDes + 2,
    kUModel = kDqDes + 2,
    kURobust = kUModel + 2,
    kUCmd = kURobust + 2,
    kU = kUCmd + 2,
    kUMeas = kU + 2,
    kSNorm = kUMeas + 2,
    kWNorm,
    kParameters,  // then P parameter columns
};

template <typename Sample>
auto vectorsOf(Sample& s) {  // the Vec2 members in stream order, from kQ
    return std::array{&s.q,        &s.dq,    &s.q_des, &s.dq_des, &s.u_model,
                      &s.u_robust, &s.u_cmd, &s.u,     &s.u_meas};
}

double asDouble(std::uint64_t bits) { return std::bit_cast<double>(bits); }
std::uint64_t bitsOf(double x) { return std::bit_cast<std::uint64_t>(x); }

// How many hints a column has and what the h-th one is (from columns decoded before it).
// u_cmd is what the controller summed (u_model + u_robust), u the limited u_cmd, and the
// simulator's measured torque the u applied this cycle or the one before.
int hintCount(int c) {
    if (c >= kUCmd && c < kU + 2) return 1;
    if (c >= kUMeas && c < kUMeas + 2) return 2;
    return 0;
}
void hint(const std::vector<std::vector<std::uint64_t>>& cols, int c, int h,
          std::span<std::uint64_t> into) {
    const std::size_t n = into.size();
    if (h < 0 || h >= hintCount(c)) {
        throw DbError(fmt::format("telemetry chunk is corrupt: column {} has no hint {}", c, h));
    }
    if (c >= kUCmd && c < kUCmd + 2) {
        const auto& a = cols[static_cast<std::size_t>(kUModel + c - kUCmd)];
        const auto& b = cols[static_cast<std::size_t>(kURobust + c - kUCmd)];
        for (std::size_t k = 0; k < n; ++k) into[k] = bitsOf(asDouble(a[k]) + asDouble(b[k]));
    } else if (c >= kU && c < kU + 2) {
        std::copy_n(cols[static_cast<std::size_t>(kUCmd + c - kU)].begin(), n, into.begin());
    } else {
        const auto& u = cols[static_cast<std::size_t>(kU + c - kUMeas)];
        for (std::size_t k = 0; k < n; ++k) into[k] = h == 0 ? u[k] : (k > 0 ? u[k - 1] : 0);
    }
}

// The stream's largest size for n samples: bounds m before anything is allocated.
std::size_t maxStreamSize(std::size_t n, int p) {
    return static_cast<std::size_t>(kParameters + p) * (2 + 8 + 8 * n) + n * (1 + 1 + 4);
}

struct ZstdContexts {  // one per thread: a context is costly to make for every chunk
    std::unique_ptr<ZSTD_CCtx, decltype(&ZSTD_freeCCtx)> c{ZSTD_createCCtx(), ZSTD_freeCCtx};
    std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> d{ZSTD_createDCtx(), ZSTD_freeDCtx};
};
ZstdContexts& zstd() {
    thread_local ZstdContexts contexts;
    return contexts;
}

template <typename T>
T read(std::span<const std::uint8_t> in, std::size_t offset) {
    T value;
    std::memcpy(&value, in.data() + offset, sizeof(T));
    return value;
}

}  // namespace

std::vector<std::uint8_t> encode(std::span<const TelemetrySample> samples,
                                 const EncodeOptions& options) {
    const std::size_t n = samples.size();
    int p = 0;
    for (const auto& s : samples) {
        p = std::max(p, std::min<int>(s.parameter_count, kMaxLoggedParameters));
    }
    std::vector<std::vector<std::uint64_t>> cols(static_cast<std::size_t>(kParameters + p),
                                                 std::vector<std::uint64_t>(n));
    std::vector<std::uint8_t> counts(n), states(n);
    std::vector<std::uint32_t> flags(n);
    for (std::size_t i = 0; i < n; ++i) {
        const TelemetrySample& s = samples[i];
        cols[kCycle][i] = s.cycle;
        cols[kT][i] = bitsOf(s.t);
        const auto vectors = vectorsOf(s);
        for (std::size_t v = 0; v < vectors.size(); ++v) {
            for (int j = 0; j < kJoints; ++j) cols[kQ + 2 * v + j][i] = bitsOf((*vectors[v])[j]);
        }
        cols[kSNorm][i] = bitsOf(s.s_norm);
        cols[kWNorm][i] = bitsOf(s.w_norm);
        // Past a sample's count the array holds whatever was there: store 0.
        for (int k = 0; k < p; ++k) {
            cols[static_cast<std::size_t>(kParameters + k)][i] =
                bitsOf(k < s.parameter_count ? s.parameters[k] : 0.0);
        }
        counts[i] = std::min<std::uint8_t>(s.parameter_count, kMaxLoggedParameters);
        states[i] = static_cast<std::uint8_t>(s.state);
        flags[i] = s.flags;
    }
    std::vector<std::uint8_t> stream;
    stream.reserve(maxStreamSize(n, p));
    std::vector<std::vector<std::uint64_t>> hints;
    for (int c = 0; c < static_cast<int>(cols.size()); ++c) {
        hints.assign(static_cast<std::size_t>(hintCount(c)), std::vector<std::uint64_t>(n));
        for (int h = 0; h < hintCount(c); ++h) hint(cols, c, h, hints[static_cast<std::size_t>(h)]);
        column::encodeColumn(stream, cols[static_cast<std::size_t>(c)], hints, options.choices);
    }
    column::putValues<std::uint8_t>(stream, counts, true);  // always shuffled: no tag
    column::putValues<std::uint8_t>(stream, states, true);
    column::putValues<std::uint32_t>(stream, flags, true);

    std::vector<std::uint8_t> out(kHeaderSize + ZSTD_compressBound(stream.size()));
    std::memcpy(out.data(), kMagic, 4);
    const std::array<std::uint8_t, 4> version_p{static_cast<std::uint8_t>(kVersion & 0xff),
                                                static_cast<std::uint8_t>(kVersion >> 8),
                                                static_cast<std::uint8_t>(p), 0};
    std::memcpy(out.data() + 4, version_p.data(), 4);
    const auto n32 = static_cast<std::uint32_t>(n);
    const auto m32 = static_cast<std::uint32_t>(stream.size());
    std::memcpy(out.data() + 8, &n32, 4);
    std::memcpy(out.data() + 12, &m32, 4);
    ZSTD_CCtx* cctx = zstd().c.get();
    // The frame's checksum (4 bytes) makes a corrupt chunk fail to decode, not read back wrong.
    ZSTD_CCtx_setParameter(cctx, ZSTD_c_compressionLevel, options.zstd_level);
    ZSTD_CCtx_setParameter(cctx, ZSTD_c_checksumFlag, 1);
    const std::size_t packed = ZSTD_compress2(
        cctx, out.data() + kHeaderSize, out.size() - kHeaderSize, stream.data(), stream.size());
    if (ZSTD_isError(packed)) {
        throw DbError(
            fmt::format("cannot compress a telemetry chunk (zstd: {})", ZSTD_getErrorName(packed)));
    }
    out.resize(kHeaderSize + packed);
    return out;
}

std::vector<TelemetrySample> decode(std::span<const std::uint8_t> blob) {
    const int p = read<std::uint8_t>(blob, 6);
    const auto n = read<std::uint32_t>(blob, 8);
    const auto m = read<std::uint32_t>(blob, 12);
    if (p > kMaxLoggedParameters || n > kMaxSamples || m > maxStreamSize(n, p) || blob[7] != 0) {
        throw DbError(fmt::format(
            "telemetry chunk is corrupt: its header says {} samples, {} parameter columns, {} "
            "bytes of columns and {} in its reserved byte",
            n, p, m, blob[7]));
    }
    std::vector<std::uint8_t> stream(m);
    const std::size_t unpacked = ZSTD_decompressDCtx(
        zstd().d.get(), stream.data(), m, blob.data() + kHeaderSize, blob.size() - kHeaderSize);
    if (ZSTD_isError(unpacked) || unpacked != m) {
        throw DbError(fmt::format(
            "telemetry chunk is corrupt: it does not decompress to its {} bytes (zstd: {})", m,
            ZSTD_isError(unpacked) ? ZSTD_getErrorName(unpacked) : "a different size"));
    }
    column::ByteReader in(stream);
    std::vector<std::vector<std::uint64_t>> cols(static_cast<std::size_t>(kParameters + p),
                                                 std::vector<std::uint64_t>(n));
    for (int c = 0; c < static_cast<int>(cols.size()); ++c) {
        column::decodeColumn(in, cols[static_cast<std::size_t>(c)],
                             [&](int h, std::span<std::uint64_t> into) { hint(cols, c, h, into); });
    }
    std::vector<std::uint8_t> counts(n), states(n);
    std::vector<std::uint32_t> flags(n);
    column::getValues<std::uint8_t>(in, counts, true);
    column::getValues<std::uint8_t>(in, states, true);
    column::getValues<std::uint32_t>(in, flags, true);
    if (!in.atEnd()) throw DbError("telemetry chunk is corrupt: bytes after its last column");

    std::vector<TelemetrySample> samples(n);
    for (std::size_t i = 0; i < n; ++i) {
        TelemetrySample& s = samples[i];
        s.cycle = cols[kCycle][i];
        s.t = asDouble(cols[kT][i]);
        const auto vectors = vectorsOf(s);
        for (std::size_t v = 0; v < vectors.size(); ++v) {
            for (int j = 0; j < kJoints; ++j) (*vectors[v])[j] = asDouble(cols[kQ + 2 * v + j][i]);
        }
        s.s_norm = asDouble(cols[kSNorm][i]);
        s.w_norm = asDouble(cols[kWNorm][i]);
        for (int k = 0; k < p; ++k) {
            s.parameters[static_cast<std::size_t>(k)] =
                asDouble(cols[static_cast<std::size_t>(kParameters + k)][i]);
        }
        if (counts[i] > p) {
            throw DbError(fmt::format(
                "telemetry chunk is corrupt: sample {} has {} parameters of the chunk's {}", i,
                counts[i], p));
        }
        s.parameter_count = counts[i];
        s.state = static_cast<SessionState>(states[i]);  // opaque here: newer states read back
        s.flags = flags[i];
    }
    return samples;
}

}  // namespace exo::db::v3
