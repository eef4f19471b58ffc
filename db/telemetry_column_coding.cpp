#include "db/telemetry_column_coding.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "db/db_error.h"

namespace exo::db::column {
namespace {

enum Coding : std::uint8_t {
    kRaw = 0,
    kDiff = 1,
    kXor = 2,
    kHint = 3,
    kQuantum = 4,
    kQuotient = 5
};
constexpr std::uint8_t kNotShuffled = 0x80;
constexpr int kMaxDiffOrder = 4;
constexpr std::uint64_t kNegativeZeroMark = std::uint64_t{1} << 63;  // INT64_MIN as bits

std::uint64_t zigzag(std::uint64_t v) {
    return (v << 1) ^ (0 - (v >> 63));  // two's complement v -> 0, -1, 1, -2... as 0, 1, 2, 3
}
std::uint64_t unzigzag(std::uint64_t z) { return (z >> 1) ^ (0 - (z & 1)); }

// x[k] - x[k-1] with x[-1] = 0, in wrapping arithmetic: exact both ways.
void difference(std::vector<std::uint64_t>& v) {
    for (std::size_t k = v.size(); k-- > 1;) v[k] -= v[k - 1];
}
void undifference(std::span<std::uint64_t> v) {
    for (std::size_t k = 1; k < v.size(); ++k) v[k] += v[k - 1];
}

// What the residuals cost after shuffling and zstd, roughly: their significant bits.
std::uint64_t cost(std::span<const std::uint64_t> v) {
    std::uint64_t bits = 0;
    for (std::uint64_t x : v) bits += static_cast<std::uint64_t>(std::bit_width(x));
    return bits;
}

double asDouble(std::uint64_t bits) { return std::bit_cast<double>(bits); }

// A column of integers m as read from a sensor and scaled: x == m * r (the simulator's
// encoder) or x == m / r (a drive's counts over its counts per radian).
struct Scaled {
    std::uint8_t coding = kQuantum;
    double r = 0.0;
    std::vector<std::uint64_t> m;
};

// Whether every value is (double)m * r (or / r) for an integer m, filling s.m; -0.0 stands
// as kNegativeZeroMark.
bool scaledExactly(std::span<const std::uint64_t> bits, Scaled& s) {
    for (std::size_t k = 0; k < bits.size(); ++k) {
        if (bits[k] == std::bit_cast<std::uint64_t>(-0.0)) {
            s.m[k] = kNegativeZeroMark;
            continue;
        }
        const double x = asDouble(bits[k]);
        const double q = std::nearbyint(s.coding == kQuantum ? x / s.r : x * s.r);
        if (!(std::abs(q) < 0x1p53)) return false;
        const auto qi = static_cast<std::int64_t>(q);
        const double back =
            s.coding == kQuantum ? static_cast<double>(qi) * s.r : static_cast<double>(qi) / s.r;
        if (std::bit_cast<std::uint64_t>(back) != bits[k]) return false;
        s.m[k] = static_cast<std::uint64_t>(qi);
    }
    return true;
}

// When the column is such: its step from an approximate GCD of the steps between values,
// then a few neighbouring doubles of it (or of its inverse) tried on every value.
std::optional<Scaled> quantize(std::span<const std::uint64_t> bits) {
    double largest = 0.0;
    for (std::uint64_t b : bits) {
        const double x = asDouble(b);
        if (!std::isfinite(x)) return std::nullopt;
        largest = std::max(largest, std::abs(x));
    }
    if (largest == 0.0) return std::nullopt;
    const double tolerance = largest * 1e-12;
    double g = 0.0;
    for (std::size_t k = 1; k < bits.size(); ++k) {
        double b = std::abs(asDouble(bits[k]) - asDouble(bits[k - 1]));
        if (b <= tolerance) continue;
        double a = g;
        if (a < b) std::swap(a, b);
        while (b > tolerance) {  // Euclid on reals, with rounding slack
            double r = std::fmod(a, b);
            if (b - r <= tolerance) r = 0.0;
            a = b;
            b = r;
        }
        g = a;
        if (g <= tolerance * 16) return std::nullopt;
    }
    if (g == 0.0) return std::nullopt;
    const double steps = std::nearbyint(largest / g);
    if (steps < 1.0 || steps > 0x1p52) return std::nullopt;
    Scaled s;
    s.m.resize(bits.size());
    for (std::uint8_t coding : {kQuantum, kQuotient}) {
        s.coding = coding;
        s.r = coding == kQuantum ? largest / steps : steps / largest;
        for (int i = 0; i < 4; ++i) s.r = std::nextafter(s.r, 0.0);
        for (int attempt = 0; attempt < 9; ++attempt, s.r = std::nextafter(s.r, 0x1p1023)) {
            if (scaledExactly(bits, s)) return s;
        }
    }
    return std::nullopt;
}

// The best difference order (0..kMaxDiffOrder) of v, zigzagged, and its cost.
struct Residuals {
    std::uint8_t coding = kRaw;
    std::uint8_t argument = 0;
    std::vector<std::uint64_t> values;
    std::uint64_t bits = std::numeric_limits<std::uint64_t>::max();
};

void consider(Residuals& best, std::uint8_t coding, std::uint8_t argument,
              std::vector<std::uint64_t> values, std::uint64_t extra_bits = 0) {
    const std::uint64_t bits = cost(values) + extra_bits;
    if (bits < best.bits) best = {coding, argument, std::move(values), bits};
}

void considerDifferences(Residuals& best, std::uint8_t coding, std::vector<std::uint64_t> v,
                         std::uint64_t extra_bits) {
    for (int d = 1; d <= kMaxDiffOrder; ++d) {
        difference(v);
        std::vector<std::uint64_t> z(v.size());
        std::transform(v.begin(), v.end(), z.begin(), zigzag);
        consider(best, coding, static_cast<std::uint8_t>(d), std::move(z), extra_bits);
    }
}

}  // namespace

std::span<const std::uint8_t> ByteReader::take(std::size_t count) {
    if (count > bytes_.size() - pos_) {
        throw DbError(fmt::format(
            "telemetry chunk is corrupt: it ends early ({} bytes wanted at offset {} of {})", count,
            pos_, bytes_.size()));
    }
    const auto out = bytes_.subspan(pos_, count);
    pos_ += count;
    return out;
}

void encodeColumn(std::vector<std::uint8_t>& out, std::span<const std::uint64_t> bits,
                  std::span<const std::vector<std::uint64_t>> hints, const Choices& choices) {
    const std::vector<std::uint64_t> x(bits.begin(), bits.end());
    Residuals best;
    consider(best, kRaw, 0, x);
    if (choices.predict) {
        considerDifferences(best, kDiff, x, 0);
        std::vector<std::uint64_t> v(x.size());
        for (std::size_t k = 0; k < x.size(); ++k) v[k] = x[k] ^ (k > 0 ? x[k - 1] : 0);
        consider(best, kXor, 0, std::move(v));
    }
    if (choices.hints) {
        for (std::size_t h = 0; h < hints.size(); ++h) {
            std::vector<std::uint64_t> v(x.size());
            for (std::size_t k = 0; k < x.size(); ++k) v[k] = x[k] ^ hints[h][k];
            consider(best, kHint, static_cast<std::uint8_t>(h), std::move(v));
        }
    }
    std::optional<double> quantum;
    if (choices.quantum && choices.predict) {
        if (auto q = quantize(bits)) {
            const auto before = best.bits;
            considerDifferences(best, q->coding, std::move(q->m), 64);
            if (best.bits < before) quantum = q->r;
        }
    }
    put<std::uint8_t>(
        out, static_cast<std::uint8_t>(best.coding | (choices.shuffle ? 0 : kNotShuffled)));
    put<std::uint8_t>(out, best.argument);
    if (quantum) put<double>(out, *quantum);
    putValues<std::uint64_t>(out, best.values, choices.shuffle);
}

void decodeColumn(ByteReader& in, std::span<std::uint64_t> bits, const HintSource& hint) {
    const auto tag = in.get<std::uint8_t>();
    const auto argument = in.get<std::uint8_t>();
    const bool shuffled = (tag & kNotShuffled) == 0;
    const auto coding = static_cast<std::uint8_t>(tag & ~kNotShuffled);
    const auto undiff = [&] {
        if (argument < 1 || argument > kMaxDiffOrder) {
            throw DbError(fmt::format("telemetry chunk is corrupt: a column of difference order {}",
                                      argument));
        }
        for (auto& v : bits) v = unzigzag(v);
        for (int d = 0; d < argument; ++d) undifference(bits);
    };
    switch (coding) {
        case kRaw:
            getValues(in, bits, shuffled);
            return;
        case kDiff:
            getValues(in, bits, shuffled);
            undiff();
            return;
        case kXor:
            getValues(in, bits, shuffled);
            for (std::size_t k = 1; k < bits.size(); ++k) bits[k] ^= bits[k - 1];
            return;
        case kHint: {
            std::vector<std::uint64_t> prediction(bits.size());
            hint(argument, prediction);  // throws for a hint the column does not have
            getValues(in, bits, shuffled);
            for (std::size_t k = 0; k < bits.size(); ++k) bits[k] ^= prediction[k];
            return;
        }
        case kQuantum:
        case kQuotient: {
            const auto r = in.get<double>();
            getValues(in, bits, shuffled);
            undiff();
            for (auto& v : bits) {
                const auto m = static_cast<double>(static_cast<std::int64_t>(v));
                const double x = coding == kQuantum ? m * r : m / r;
                v = v == kNegativeZeroMark ? std::bit_cast<std::uint64_t>(-0.0)
                                           : std::bit_cast<std::uint64_t>(x);
            }
            return;
        }
        default:
            throw DbError(fmt::format("telemetry chunk is corrupt: unknown column coding {}", tag));
    }
}

}  // namespace exo::db::column
