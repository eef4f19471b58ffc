#include "hal/can/virtual_can_bus.h"

#include <stdexcept>

namespace exo::hal {

CanStatus VirtualCanEndpoint::send(const CanFrame& frame) noexcept {
    return network_.transmit(index_, frame);
}

CanStatus VirtualCanEndpoint::receive(CanFrame& frame, double deadline) noexcept {
    if (network_.bus_off_) return CanStatus::BusOff;
    const bool master = responder_ == nullptr && !network_.simulating_;
    if (network_.timed_) {
        if (master && count_ == 0) {
            const double now = network_.clock_->now();
            network_.runUntil(deadline > now ? deadline : now, this);
        }
    } else if (count_ == 0 && responder_ == nullptr) {
        network_.pump();
    }
    if (!pop(frame)) {
        if (network_.manual_ != nullptr && master) network_.manual_->advanceTo(deadline);
        return CanStatus::WouldBlock;
    }
    ++counters_.received;
    return CanStatus::Ok;
}

const MonotonicClock& VirtualCanEndpoint::clock() const noexcept { return network_.clock(); }

double VirtualCanEndpoint::now() const noexcept { return network_.sendTime(); }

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

void VirtualCanEndpoint::enqueue(const CanFrame& frame, std::uint64_t sequence,
                                 double stamp) noexcept {
    if (!accepts(frame) || count_ == kQueueCapacity) {
        ++counters_.dropped;
        return;
    }
    Slot& slot = slots_[(head_ + count_) % kQueueCapacity];
    slot.frame = frame;
    slot.frame.timestamp = stamp;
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

double VirtualCanNetwork::sendTime() const noexcept {
    return simulating_ ? event_time_ : clock_->now();
}

CanStatus VirtualCanNetwork::transmit(int sender, const CanFrame& frame) noexcept {
    if (observer_ != nullptr) observer_->onTransmit(sender, frame);
    VirtualCanEndpoint& from = *endpoints_[sender];
    if (bus_off_) {
        ++from.counters_.error_frames;
        return CanStatus::BusOff;
    }
    ++from.counters_.sent;
    const double now = sendTime();
    if (drop_.matches(frame)) {
        --drop_.remaining;
        ++from.counters_.dropped;
        if (!timed_) releaseDelayed(now);
        return CanStatus::Ok;  // lost on the wire: the sender cannot tell
    }
    if (delay_.matches(frame)) {
        for (DelayedFrame& d : delayed_) {
            if (d.sender >= 0) continue;
            // Untimed: +1, this call counts it; timed: counted as later frames finish.
            d = {frame, sender, delay_.frames_later + (timed_ ? 0 : 1)};
            --delay_.remaining;
            if (!timed_) releaseDelayed(now);
            return CanStatus::Ok;
        }
    }
    if (timed_) {
        if (!wire_.queue(frame, sender, now)) {
            ++from.counters_.send_would_block;
            return CanStatus::WouldBlock;  // the controllers' transmit queues are full
        }
        return CanStatus::Ok;
    }
    deliver(sender, frame, now);
    releaseDelayed(now);
    return CanStatus::Ok;
}

void VirtualCanNetwork::deliver(int sender, const CanFrame& frame, double stamp) noexcept {
    const std::uint64_t sequence = ++sequence_;
    for (const auto& endpoint : endpoints_) {
        if (endpoint->index_ != sender) endpoint->enqueue(frame, sequence, stamp);
    }
}

// Counts one more frame on the wire for every delayed frame; releases those due (timed:
// onto the wire, queued at `time`).
void VirtualCanNetwork::releaseDelayed(double time) noexcept {
    for (DelayedFrame& d : delayed_) {
        if (d.sender < 0) continue;
        if (--d.frames_left <= 0) {
            const int sender = d.sender;
            d.sender = -1;
            if (timed_) {
                wire_.queue(d.frame, sender, time);
            } else {
                deliver(sender, d.frame, time);
            }
        }
    }
}

void VirtualCanNetwork::pump() noexcept {
    if (timed_) {
        runUntil(clock_->now(), nullptr);
        return;
    }
    if (pumping_) return;
    pumping_ = true;
    serveResponders();
    pumping_ = false;
}

void VirtualCanNetwork::serveResponders() noexcept {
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
}

CanResponder* VirtualCanNetwork::nextTimer(double& time) const noexcept {
    CanResponder* first = nullptr;
    time = kNever;
    for (const auto& endpoint : endpoints_) {
        if (endpoint->responder_ == nullptr) continue;
        const double t = endpoint->responder_->nextTimerTime();
        if (t < time) {
            time = t;
            first = endpoint->responder_;
        }
    }
    return first;
}

// Events in time order: a frame leaving the wire (delivered, its receivers served at
// its arrival, the next arbitration at once), then the responders' timers, then
// arbitration for the free wire. Events never go back in time: one due before the
// simulated time happens at it.
void VirtualCanNetwork::runUntil(double until, const VirtualCanEndpoint* waiting) noexcept {
    if (simulating_) return;
    simulating_ = true;
    for (long guard = 0; guard < 100'000'000; ++guard) {
        if (waiting != nullptr && waiting->count_ > 0) break;
        const double t_wire = wire_.nextEvent();
        double t_timer = kNever;
        CanResponder* timer = nextTimer(t_timer);
        const bool wire_first = t_wire <= t_timer;
        const double t = wire_first ? t_wire : t_timer;
        if (!(t <= until)) break;
        event_time_ = t > sim_time_ ? t : sim_time_;
        sim_time_ = event_time_;
        if (manual_ != nullptr) manual_->advanceTo(event_time_);
        if (!wire_first) {
            timer->onTimer(event_time_);
            continue;
        }
        VirtualCanWire::Frame done;
        if (wire_.step(event_time_, done)) {
            deliver(done.sender, done.frame, done.end);
            releaseDelayed(done.end);
            serveResponders();
            // The next arbitration starts with the intermission's end, among the frames
            // queued by then (the receivers' immediate answers included): before anyone
            // who waited for this frame can react.
            if (wire_.nextEvent() <= event_time_) wire_.step(event_time_, done);
        }
    }
    if ((waiting == nullptr || waiting->count_ == 0) && until > sim_time_) sim_time_ = until;
    simulating_ = false;
}

}  // namespace exo::hal
