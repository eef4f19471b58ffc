#include "core/control/learned_state_blob.h"

#include <bit>
#include <cstring>

#include <fmt/format.h>
#include <zlib.h>

namespace exo {
namespace {

constexpr char kMagic[4] = {'E', 'X', 'O', 'W'};

static_assert(std::endian::native == std::endian::little,
              "the learned-state format is little-endian; add byte swapping for this target");

class Writer {
  public:
    template <typename T>
    void put(T value) {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
        bytes.insert(bytes.end(), p, p + sizeof(T));
    }
    void putBytes(const void* data, std::size_t size) {
        const auto* p = static_cast<const std::uint8_t*>(data);
        bytes.insert(bytes.end(), p, p + size);
    }
    std::vector<std::uint8_t> bytes;
};

class Reader {
  public:
    explicit Reader(std::span<const std::uint8_t> data) : data_(data) {}
    template <typename T>
    T get(const char* what) {
        T value;
        getBytes(&value, sizeof(T), what);
        return value;
    }
    void getBytes(void* out, std::size_t size, const char* what) {
        if (pos_ + size > data_.size()) {
            throw LearnedStateError(fmt::format(
                "learned-state blob is truncated: it ends before its {} ({} bytes in all)", what,
                data_.size()));
        }
        std::memcpy(out, data_.data() + pos_, size);
        pos_ += size;
    }
    std::size_t position() const { return pos_; }

  private:
    std::span<const std::uint8_t> data_;
    std::size_t pos_ = 0;
};

std::uint32_t crc32Of(std::span<const std::uint8_t> bytes) {
    return static_cast<std::uint32_t>(::crc32(0L, bytes.data(), static_cast<uInt>(bytes.size())));
}

}  // namespace

std::vector<std::uint8_t> encodeLearnedState(const LearnedState& state) {
    Writer w;
    w.putBytes(kMagic, sizeof(kMagic));
    w.put<std::uint16_t>(kLearnedStateFormatVersion);
    w.put<std::uint8_t>(static_cast<std::uint8_t>(state.kind.size()));
    w.putBytes(state.kind.data(), state.kind.size());
    w.put<std::uint8_t>(state.joints);
    w.put<std::uint8_t>(static_cast<std::uint8_t>(state.shape.size()));
    for (auto dim : state.shape) w.put<std::uint32_t>(dim);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(state.values.size()));
    w.putBytes(state.values.data(), state.values.size() * sizeof(double));
    w.put<std::uint32_t>(crc32Of(w.bytes));
    return std::move(w.bytes);
}

LearnedState decodeLearnedState(std::span<const std::uint8_t> blob) {
    Reader r(blob);
    char magic[4];
    r.getBytes(magic, sizeof(magic), "magic number");
    if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) {
        throw LearnedStateError(
            "not a learned-state blob: it does not start with the 'EXOW' magic number");
    }
    const auto version = r.get<std::uint16_t>("format version");
    if (version != kLearnedStateFormatVersion) {
        throw LearnedStateError(fmt::format(
            "learned-state format version {} is not supported (this build reads version {})",
            version, kLearnedStateFormatVersion));
    }
    if (blob.size() < 4) throw LearnedStateError("learned-state blob is truncated");
    const std::uint32_t expected_crc = crc32Of(blob.first(blob.size() - 4));
    std::uint32_t stored_crc = 0;
    std::memcpy(&stored_crc, blob.data() + blob.size() - 4, 4);

    LearnedState state;
    const auto kind_size = r.get<std::uint8_t>("kind length");
    state.kind.resize(kind_size);
    r.getBytes(state.kind.data(), kind_size, "controller kind");
    state.joints = r.get<std::uint8_t>("joint count");
    const auto shape_count = r.get<std::uint8_t>("shape count");
    for (int i = 0; i < shape_count; ++i) state.shape.push_back(r.get<std::uint32_t>("shape"));
    const auto value_count = r.get<std::uint32_t>("value count");
    if (static_cast<std::size_t>(value_count) * sizeof(double) > blob.size()) {
        throw LearnedStateError(fmt::format(
            "learned-state blob is truncated: it announces {} values but holds {} bytes",
            value_count, blob.size()));
    }
    state.values.resize(value_count);
    r.getBytes(state.values.data(), value_count * sizeof(double), "values");
    if (r.position() + 4 != blob.size()) {
        throw LearnedStateError(
            fmt::format("learned-state blob has {} bytes where its header announces {}",
                        blob.size(), r.position() + 4));
    }
    if (stored_crc != expected_crc) {
        throw LearnedStateError(fmt::format(
            "learned-state blob is corrupt: checksum {:08x} does not match its content ({:08x})",
            stored_crc, expected_crc));
    }
    return state;
}

}  // namespace exo
