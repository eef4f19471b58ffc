#include "hal/can/virtual_can_wire.h"

#include <algorithm>

#include "hal/can/can_bit_timing.h"

namespace exo::hal {

// The arbitration field as sent, bit for bit: base id, RTR (base) or SRR (extended, 1),
// IDE, then the extension and RTR of an extended frame.
std::uint64_t arbitrationKey(const CanFrame& f) noexcept {
    const std::uint64_t rtr = f.rtr ? 1 : 0;
    if (!f.extended) return (std::uint64_t{f.id & 0x7FF} << 21) | (rtr << 20);
    const std::uint64_t base = (f.id >> 18) & 0x7FF;
    return (base << 21) | (1u << 20) | (1u << 19) | (std::uint64_t{f.id & 0x3FFFF} << 1) | rtr;
}

bool VirtualCanWire::queue(const CanFrame& frame, int sender, double ready) noexcept {
    if (count_ == kCapacity) return false;
    Frame& f = waiting_[count_++];
    f.frame = frame;
    f.sender = sender;
    f.ready = ready;
    f.order = next_order_++;
    return true;
}

double VirtualCanWire::earliestReady() const noexcept {
    double t = kNever;
    for (int i = 0; i < count_; ++i) t = std::min(t, waiting_[i].ready);
    return t;
}

double VirtualCanWire::nextEvent() const noexcept {
    if (on_wire_) return current_.end;
    if (count_ == 0) return kNever;
    return std::max(free_at_, earliestReady());
}

int VirtualCanWire::winner(double time) const noexcept {
    int best = -1;
    for (int i = 0; i < count_; ++i) {
        const Frame& f = waiting_[i];
        if (f.ready > time) continue;
        if (best < 0) {
            best = i;
            continue;
        }
        const std::uint64_t a = arbitrationKey(f.frame);
        const std::uint64_t b = arbitrationKey(waiting_[best].frame);
        if (a < b || (a == b && f.order < waiting_[best].order)) best = i;
    }
    return best;
}

bool VirtualCanWire::step(double time, Frame& done) noexcept {
    if (on_wire_) {
        done = current_;
        on_wire_ = false;
        free_at_ = current_.end;
        return true;
    }
    const int i = winner(time);
    if (i < 0) return false;
    current_ = waiting_[i];
    waiting_[i] = waiting_[--count_];
    const int bits = frameBits(current_.frame);
    current_.start = time;
    current_.end = time + bits / bitrate_;
    on_wire_ = true;
    busy_seconds_ += bits / bitrate_;
    bits_ += static_cast<std::uint64_t>(bits);
    return false;
}

void VirtualCanWire::clear() noexcept {
    count_ = 0;
    on_wire_ = false;
}

}  // namespace exo::hal
