#include "db/telemetry_chunk_codec.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include <fmt/format.h>
#include <zlib.h>

#include "db/db_error.h"
#include "db/telemetry_chunk_v3.h"

namespace exo::db {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the telemetry layout is little-endian; add byte swapping for this target");

constexpr char kMagic[4] = {'E', 'X', 'T', 'C'};
constexpr std::size_t kHeaderSize = 16;
// q, dq, q_des, dq_des, u, u_cmd, u_model, u_robust; version 2 adds u_meas.
constexpr int vectorColumns(std::uint16_t version) { return version >= 2 ? 9 : 8; }

// The Vec2 members in column order; the same list serves both directions.
template <typename Sample>
auto vectorsOf(Sample& s) {
    return std::array{&s.q,     &s.dq,      &s.q_des,    &s.dq_des, &s.u,
                      &s.u_cmd, &s.u_model, &s.u_robust, &s.u_meas};
}

// Writes or reads one column at a time, byte-shuffled.
class ColumnBlock {
  public:
    ColumnBlock(std::size_t n, std::vector<std::uint8_t> bytes) : n_(n), bytes_(std::move(bytes)) {}

    template <typename T, typename Get>
    void write(Get get) {
        if (pos_ + sizeof(T) * n_ > bytes_.size())
            throw DbError("telemetry chunk: column overflow");
        const std::size_t base = pos_;
        pos_ += sizeof(T) * n_;
        for (std::size_t i = 0; i < n_; ++i) {
            const T value = get(i);
            std::uint8_t raw[sizeof(T)];
            std::memcpy(raw, &value, sizeof(T));
            for (std::size_t b = 0; b < sizeof(T); ++b) bytes_[base + b * n_ + i] = raw[b];
        }
    }
    template <typename T, typename Set>
    void read(Set set) {
        if (pos_ + sizeof(T) * n_ > bytes_.size()) {
            throw DbError("telemetry chunk is corrupt: its columns end early");
        }
        for (std::size_t i = 0; i < n_; ++i) {
            std::uint8_t raw[sizeof(T)];
            for (std::size_t b = 0; b < sizeof(T); ++b) raw[b] = bytes_[pos_ + b * n_ + i];
            T value;
            std::memcpy(&value, raw, sizeof(T));
            set(i, value);
        }
        pos_ += sizeof(T) * n_;
    }
    std::vector<std::uint8_t>& bytes() { return bytes_; }
    std::size_t position() const { return pos_; }

  private:
    std::size_t n_;
    std::vector<std::uint8_t> bytes_;
    std::size_t pos_ = 0;
};

std::size_t columnBytes(std::size_t n, int vector_columns, int parameter_columns) {
    return n * (8 + 8 + 8 * (static_cast<std::size_t>(vector_columns) * kJoints + 2) + 1 +
                8 * static_cast<std::size_t>(parameter_columns) + 1 + 4);
}

// Both directions walk the same column list, so the layout is written down once.
template <typename Access>
void walkColumns(Access&& a, int vector_columns, int parameter_columns) {
    a.template column<std::uint64_t>([](auto& s) -> auto& { return s.cycle; });
    a.template column<double>([](auto& s) -> auto& { return s.t; });
    for (int v = 0; v < vector_columns; ++v) {
        for (int j = 0; j < kJoints; ++j) {
            a.template column<double>([ v, j ](auto& s) -> auto& { return (*vectorsOf(s)[v])[j]; });
        }
    }
    a.template column<double>([](auto& s) -> auto& { return s.s_norm; });
    a.template column<double>([](auto& s) -> auto& { return s.w_norm; });
    a.template column<std::uint8_t>([](auto& s) -> auto& { return s.parameter_count; });
    for (int p = 0; p < parameter_columns; ++p) {
        a.parameterColumn(p);
    }
    a.template column<SessionState>([](auto& s) -> auto& { return s.state; });
    a.template column<std::uint32_t>([](auto& s) -> auto& { return s.flags; });
}

struct Encoder {
    std::span<const TelemetrySample> samples;
    ColumnBlock block;
    template <typename T, typename Field>
    void column(Field field) {
        block.write<T>([&](std::size_t i) { return static_cast<T>(field(samples[i])); });
    }
    // Past a sample's count the array holds whatever was there: store 0.
    void parameterColumn(int p) {
        block.write<double>([&](std::size_t i) {
            return p < samples[i].parameter_count ? samples[i].parameters[p] : 0.0;
        });
    }
};

struct Decoder {
    std::vector<TelemetrySample>& samples;
    ColumnBlock block;
    template <typename T, typename Field>
    void column(Field field) {
        block.read<T>([&](std::size_t i, T value) { field(samples[i]) = value; });
    }
    void parameterColumn(int p) {
        column<double>([p](TelemetrySample& s) -> double& { return s.parameters[p]; });
    }
};

template <typename T>
void put(std::vector<std::uint8_t>& out, T value) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    out.insert(out.end(), p, p + sizeof(T));
}

template <typename T>
T get(std::span<const std::uint8_t> in, std::size_t offset) {
    T value;
    std::memcpy(&value, in.data() + offset, sizeof(T));
    return value;
}

}  // namespace

std::vector<std::uint8_t> encodeTelemetryChunk(std::span<const TelemetrySample> samples,
                                               std::uint16_t layout_version) {
    if (layout_version == 3) return v3::encode(samples);
    if (layout_version < 1 || layout_version > 3) {
        throw DbError(fmt::format("cannot write telemetry layout version {}", layout_version));
    }
    int parameter_columns = 0;
    for (const auto& s : samples) {
        parameter_columns =
            std::max(parameter_columns, std::min<int>(s.parameter_count, kMaxLoggedParameters));
    }
    const int vectors = vectorColumns(layout_version);
    const std::size_t raw_size = columnBytes(samples.size(), vectors, parameter_columns);
    Encoder enc{samples, ColumnBlock(samples.size(), std::vector<std::uint8_t>(raw_size))};
    walkColumns(enc, vectors, parameter_columns);
    const std::vector<std::uint8_t>& raw = enc.block.bytes();

    std::vector<std::uint8_t> out;
    out.reserve(kHeaderSize + compressBound(static_cast<uLong>(raw.size())));
    out.insert(out.end(), kMagic, kMagic + 4);
    put<std::uint16_t>(out, layout_version);
    put<std::uint8_t>(out, static_cast<std::uint8_t>(parameter_columns));
    put<std::uint8_t>(out, 0);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(samples.size()));
    put<std::uint32_t>(out, static_cast<std::uint32_t>(raw.size()));
    uLongf packed = compressBound(static_cast<uLong>(raw.size()));
    out.resize(kHeaderSize + packed);
    // Level 1: most of the gain for a fraction of the time (the recorder must keep up).
    const int rc =
        compress2(out.data() + kHeaderSize, &packed, raw.data(), static_cast<uLong>(raw.size()), 1);
    if (rc != Z_OK)
        throw DbError(fmt::format("cannot compress a telemetry chunk (zlib error {})", rc));
    out.resize(kHeaderSize + packed);
    return out;
}

std::vector<TelemetrySample> decodeTelemetryChunk(std::span<const std::uint8_t> blob) {
    if (blob.size() < kHeaderSize || std::memcmp(blob.data(), kMagic, 4) != 0) {
        throw DbError("not a telemetry chunk: it does not start with the 'EXTC' header");
    }
    const auto version = get<std::uint16_t>(blob, 4);
    if (version < 1 || version > kTelemetryLayoutVersion) {
        throw DbError(fmt::format(
            "telemetry chunk layout version {} is not supported (this build reads versions 1 to "
            "{})",
            version, kTelemetryLayoutVersion));
    }
    if (version == 3) return v3::decode(blob);
    const int vectors = vectorColumns(version);
    const int parameter_columns = get<std::uint8_t>(blob, 6);
    const auto n = get<std::uint32_t>(blob, 8);
    const auto raw_size = get<std::uint32_t>(blob, 12);
    if (parameter_columns > kMaxLoggedParameters) {
        throw DbError(fmt::format("telemetry chunk is corrupt: {} parameter columns (at most {})",
                                  parameter_columns, kMaxLoggedParameters));
    }
    const std::size_t expected = columnBytes(n, vectors, parameter_columns);
    if (raw_size != expected) {
        throw DbError(
            fmt::format("telemetry chunk is corrupt: {} bytes of columns for {} samples "
                        "(expected {})",
                        raw_size, n, expected));
    }
    std::vector<std::uint8_t> raw(raw_size);
    uLongf unpacked = raw_size;
    const int rc = uncompress(raw.data(), &unpacked, blob.data() + kHeaderSize,
                              static_cast<uLong>(blob.size() - kHeaderSize));
    if (rc != Z_OK || unpacked != raw_size) {
        throw DbError(
            fmt::format("telemetry chunk is corrupt: it does not inflate (zlib error {})", rc));
    }
    std::vector<TelemetrySample> samples(n);
    Decoder dec{samples, ColumnBlock(n, std::move(raw))};
    walkColumns(dec, vectors, parameter_columns);
    for (const auto& s : samples) {
        if (static_cast<std::uint8_t>(s.state) > kLastSessionState ||
            s.parameter_count > parameter_columns) {
            throw DbError(
                "telemetry chunk is corrupt: a sample has an invalid state or parameter count");
        }
    }
    return samples;
}

bool sameStoredBits(const TelemetrySample& a, const TelemetrySample& b) {
    const auto same = [](double x, double y) {
        return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
    };
    bool equal = a.cycle == b.cycle && same(a.t, b.t) && same(a.s_norm, b.s_norm) &&
                 same(a.w_norm, b.w_norm) && a.parameter_count == b.parameter_count &&
                 a.state == b.state && a.flags == b.flags;
    const auto va = vectorsOf(a);
    const auto vb = vectorsOf(b);
    for (std::size_t v = 0; v < va.size(); ++v) {
        for (int j = 0; j < kJoints; ++j) equal = equal && same((*va[v])[j], (*vb[v])[j]);
    }
    for (std::size_t p = 0; p < a.parameters.size(); ++p) {
        equal = equal && same(a.parameters[p], b.parameters[p]);
    }
    return equal;
}

}  // namespace exo::db
