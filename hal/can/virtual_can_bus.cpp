#include "hal/can/virtual_can_bus.h"

#include <stdexcept>

namespace exo::hal {

CanStatus VirtualCanEndpoint::send(const CanFrame& frame) noexcept {
    return network_.transmit(index_, frame);
}

CanStatus VirtualCanEndpoint::receive(CanFrame& frame, double deadline) noexcept {
    if (network_.bus_off_) return CanStatus::BusOff;
    if (count_ == 0 && responder_ == nullptr) network_.pump();
    if (!pop(frame)) {
        if (network_.manual_ != nullptr) network_.manual_->advanceTo(deadline);
        return CanStatus::WouldBlock;
    }
    ++counters_.received;
    return CanStatus::Ok;
}

const MonotonicClock& VirtualCanEndpoint::clock() const noexcept { return network_.clock(); }

void VirtualCanEndpoint::setFilters(const CanFilter* filters, int count) {
    if (count < 0 || count > static_cast<int>(filters_.size())) {
        throw std::invalid_argument("virtual CAN bus: at most 16 receive filters");
    }
    for (int i = 0; i < count; ++i) filters_[i] = filters[i];
    filter_count_ = count;
}

bool VirtualCanEndpoint::accepts(const CanFrame& frame) const noexcept {
    if (filter_count_ == 0) return true;
    for (int i = 0; i < filter_count_; ++i) {
        if ((frame.id & filters_[i].mask) == (filters_[i].id & filters_[i].mask)) return true;
    }
    return false;
}

void VirtualCanEndpoint::enqueue(const CanFrame& frame, std::uint64_t sequence) noexcept {
    if (!accepts(frame) || count_ == kQueueCapacity) {
        ++counters_.dropped;
        return;
    }
    Slot& slot = slots_[(head_ + count_) % kQueueCapacity];
    slot.frame = frame;
    slot.frame.timestamp = network_.clock_->now();
    slot.sequence = sequence;
    ++count_;
}

bool VirtualCanEndpoint::pop(CanFrame& frame) noexcept {
    if (count_ == 0) return false;
    frame = slots_[head_].frame;
    head_ = (head_ + 1) % kQueueCapacity;
    --count_;
    return true;
}

VirtualCanEndpoint& VirtualCanNetwork::addEndpoint() {
    endpoints_.push_back(
        std::make_unique<VirtualCanEndpoint>(*this, static_cast<int>(endpoints_.size())));
    return *endpoints_.back();
}

void VirtualCanNetwork::attachResponder(VirtualCanEndpoint& endpoint, CanResponder& responder) {
    endpoint.responder_ = &responder;
}

void VirtualCanNetwork::dropFrames(std::uint32_t match, std::uint32_t mask, int count) noexcept {
    drop_ = {match, mask, count, 0};
}

void VirtualCanNetwork::delayFrames(std::uint32_t match, std::uint32_t mask, int count,
                                    int frames_later) noexcept {
    delay_ = {match, mask, count, frames_later};
}

CanStatus VirtualCanNetwork::transmit(int sender, const CanFrame& frame) noexcept {
    VirtualCanEndpoint& from = *endpoints_[sender];
    if (bus_off_) {
        ++from.counters_.error_frames;
        return CanStatus::BusOff;
    }
    ++from.counters_.sent;
    if (drop_.matches(frame)) {
        --drop_.remaining;
        ++from.counters_.dropped;
        releaseDelayed();
        return CanStatus::Ok;  // lost on the wire: the sender cannot tell
    }
    if (delay_.matches(frame)) {
        for (DelayedFrame& d : delayed_) {
            if (d.sender >= 0) continue;
            d = {frame, sender, delay_.frames_later + 1};  // +1: this call counts it
            --delay_.remaining;
            releaseDelayed();
            return CanStatus::Ok;
        }
    }
    deliver(sender, frame);
    releaseDelayed();
    return CanStatus::Ok;
}

void VirtualCanNetwork::deliver(int sender, const CanFrame& frame) noexcept {
    const std::uint64_t sequence = ++sequence_;
    for (const auto& endpoint : endpoints_) {
        if (endpoint->index_ != sender) endpoint->enqueue(frame, sequence);
    }
}

// Counts one more frame on the wire for every delayed frame; releases those due.
void VirtualCanNetwork::releaseDelayed() noexcept {
    for (DelayedFrame& d : delayed_) {
        if (d.sender < 0) continue;
        if (--d.frames_left <= 0) {
            const int sender = d.sender;
            d.sender = -1;
            deliver(sender, d.frame);
        }
    }
}

void VirtualCanNetwork::pump() noexcept {
    if (pumping_) return;
    pumping_ = true;
    for (;;) {
        VirtualCanEndpoint* next = nullptr;
        for (const auto& endpoint : endpoints_) {
            if (endpoint->responder_ == nullptr || endpoint->count_ == 0) continue;
            if (next == nullptr || endpoint->headSequence() < next->headSequence()) {
                next = endpoint.get();
            }
        }
        if (next == nullptr || !next->responder_->serviceOneFrame()) break;
    }
    pumping_ = false;
}

}  // namespace exo::hal
