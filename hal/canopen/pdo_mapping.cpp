#include "hal/canopen/pdo_mapping.h"

namespace exo::hal::canopen {

PdoMapping::PdoMapping(std::initializer_list<PdoEntry> entries) {
    for (const PdoEntry& e : entries) add(e);
}

bool PdoMapping::add(PdoEntry entry) noexcept {
    if (count_ == kMaxEntries) return false;
    if (entry.bits != 8 && entry.bits != 16 && entry.bits != 32) return false;
    if (byteLength() + entry.bits / 8 > 8) return false;
    entries_[count_++] = entry;
    return true;
}

int PdoMapping::byteLength() const noexcept {
    int bytes = 0;
    for (int i = 0; i < count_; ++i) bytes += entries_[i].bits / 8;
    return bytes;
}

CanFrame PdoMapping::encode(std::uint32_t cob_id, const std::uint32_t* values) const noexcept {
    CanFrame f;
    f.id = cob_id;
    int offset = 0;
    for (int i = 0; i < count_; ++i) {
        for (int b = 0; b < entries_[i].bits / 8; ++b) {
            f.data[offset++] = static_cast<std::uint8_t>(values[i] >> (8 * b));
        }
    }
    f.dlc = static_cast<std::uint8_t>(offset);
    return f;
}

bool PdoMapping::decode(const CanFrame& frame, std::uint32_t* values) const noexcept {
    if (frame.rtr || frame.dlc != byteLength()) return false;
    int offset = 0;
    for (int i = 0; i < count_; ++i) {
        std::uint32_t v = 0;
        for (int b = 0; b < entries_[i].bits / 8; ++b) {
            v |= std::uint32_t{frame.data[offset++]} << (8 * b);
        }
        values[i] = v;
    }
    return true;
}

}  // namespace exo::hal::canopen
