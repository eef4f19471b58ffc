#pragma once
// The column codings of telemetry layout 3 (telemetry_chunk_v3.h): one column of n 64-bit
// values (a double's bits, or the cycle counter) turned into bytes that zstd then packs well,
// and back, exactly. The encoder tries every coding and keeps the one whose residuals need
// the fewest bits; each is exact by construction (wrapping integer arithmetic, XOR) or checked
// value for value before it is chosen (the quantum). A column is written as
//   u8 coding | u8 argument | payload
// coding (the low 7 bits; bit 7 set: the payload is not byte-shuffled):
//   0 raw      the values
//   1 diff     argument d = 1..4: the d-th difference (x[-1] = 0), zigzag
//   2 xor      each value XOR the one before (Gorilla's idea, without its bit packing)
//   3 hint     argument h: each value XOR the column's h-th hint (e.g. u_cmd against
//              u_model + u_robust, computed from columns decoded before it)
//   4 quantum  argument d: f64 r | the integers m with x = m * r (an encoder's resolution),
//              d-th difference, zigzag; m = INT64_MIN stands for -0.0
//   5 quotient as 4, with x = m / r (a drive's counts over its counts per radian)
// then n 8-byte values, byte-shuffled (all first bytes, then all second bytes...).
#include <cstdint>
#include <cstring>
#include <functional>
#include <span>
#include <vector>

namespace exo::db::column {

// Reads with bounds checks (throws DbError "telemetry chunk is corrupt: ...").
class ByteReader {
  public:
    explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
    std::span<const std::uint8_t> take(std::size_t count);
    template <typename T>
    T get() {
        T value;
        std::memcpy(&value, take(sizeof(T)).data(), sizeof(T));
        return value;
    }
    bool atEnd() const { return pos_ == bytes_.size(); }

  private:
    std::span<const std::uint8_t> bytes_;
    std::size_t pos_ = 0;
};

template <typename T>
void put(std::vector<std::uint8_t>& out, T value) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    out.insert(out.end(), p, p + sizeof(T));
}

// Fixed-width values, byte-shuffled (or not), both ways.
template <typename T>
void putValues(std::vector<std::uint8_t>& out, std::span<const T> values, bool shuffle) {
    const std::size_t n = values.size();
    const std::size_t base = out.size();
    out.resize(base + n * sizeof(T));
    std::uint8_t* dst = out.data() + base;
    if (!shuffle) {
        std::memcpy(dst, values.data(), n * sizeof(T));
        return;
    }
    for (std::size_t i = 0; i < n; ++i) {
        std::uint8_t raw[sizeof(T)];
        std::memcpy(raw, &values[i], sizeof(T));
        for (std::size_t b = 0; b < sizeof(T); ++b) dst[b * n + i] = raw[b];
    }
}
template <typename T>
void getValues(ByteReader& in, std::span<T> values, bool shuffled) {
    const std::size_t n = values.size();
    const std::uint8_t* src = in.take(n * sizeof(T)).data();
    if (!shuffled) {
        std::memcpy(values.data(), src, n * sizeof(T));
        return;
    }
    for (std::size_t i = 0; i < n; ++i) {
        std::uint8_t raw[sizeof(T)];
        for (std::size_t b = 0; b < sizeof(T); ++b) raw[b] = src[b * n + i];
        std::memcpy(&values[i], raw, sizeof(T));
    }
}

// What the encoder may try; every coding stays decodable whatever is switched off here.
struct Choices {
    bool predict = true;  // diff and xor (off: raw only)
    bool hints = true;
    bool quantum = true;
    bool shuffle = true;
};

// The encoder is given every hint of the column (as bits); the decoder asks for the one the
// column was written against, when it was.
void encodeColumn(std::vector<std::uint8_t>& out, std::span<const std::uint64_t> bits,
                  std::span<const std::vector<std::uint64_t>> hints, const Choices& choices);
using HintSource = std::function<void(int hint, std::span<std::uint64_t> into)>;
// Fills `bits` (its size is the sample count).
void decodeColumn(ByteReader& in, std::span<std::uint64_t> bits, const HintSource& hint);

}  // namespace exo::db::column
