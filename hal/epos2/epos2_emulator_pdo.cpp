// The emulated EPOS2's PDOs (CiA 301): RPDOs latched until the next SYNC (synchronous,
// types 0..240) or applied on arrival (254/255); TPDOs on SYNC (type n: every n-th; 0:
// on SYNC when changed) after the processing time, or on change (254/255) with their
// inhibit time and event timer. Frames the drive sends later wait in a small queue.
#include <algorithm>

#include "hal/canopen/cob_id.h"
#include "hal/canopen/emcy.h"
#include "hal/epos2/epos2_emulator.h"

namespace exo::hal {
namespace {

bool sameFrame(const CanFrame& a, const CanFrame& b) {
    return a.id == b.id && a.dlc == b.dlc &&
           std::equal(a.data.begin(), a.data.begin() + a.dlc, b.data.begin());
}

}  // namespace

void Epos2Emulator::onRpdo(const CanFrame& frame) noexcept {
    for (int n = 0; n < 4; ++n) {
        const epos2::PdoParameters& p = od_.rpdo[n];
        if (!p.enabled() || frame.id != (p.cob_id & 0x7FF)) continue;
        std::uint32_t values[canopen::PdoMapping::kMaxEntries];
        if (!p.mapping.decode(frame, values)) {
            send(canopen::encodeEmcy(node_, 0x8210, 0x11));  // PDO length error; not a fault
            return;
        }
        if (p.synchronous()) {  // the latest before the SYNC wins
            std::copy(values, values + p.mapping.size(), latched_[n].values.begin());
            latched_[n].pending = true;
        } else if (p.asynchronous()) {
            applyRpdo(n, values);
        }
        return;
    }
}

void Epos2Emulator::applyRpdo(int n, const std::uint32_t* values) noexcept {
    const epos2::PdoParameters& p = od_.rpdo[n];
    for (int i = 0; i < p.mapping.size(); ++i) od_.writeMapped(p.mapping.entry(i), values[i]);
    // A mapped controlword acts every time it arrives (as written), even unchanged.
    afterWrite();
}

void Epos2Emulator::applyLatchedRpdos() noexcept {
    for (int n = 0; n < 4; ++n) {
        if (!latched_[n].pending) continue;
        latched_[n].pending = false;
        if (od_.rpdo[n].enabled() && od_.rpdo[n].synchronous()) {
            applyRpdo(n, latched_[n].values.data());
        }
    }
}

CanFrame Epos2Emulator::encodeTpdo(int n) noexcept {
    const epos2::PdoParameters& p = od_.tpdo[n];
    std::uint32_t values[canopen::PdoMapping::kMaxEntries]{};
    for (int i = 0; i < p.mapping.size(); ++i) od_.readMapped(p.mapping.entry(i), values[i]);
    return p.mapping.encode(p.cob_id & 0x7FF, values);
}

void Epos2Emulator::sendSyncTpdos() noexcept {
    const double due = now_ + processing_time_;
    for (int n = 0; n < 4; ++n) {
        const epos2::PdoParameters& p = od_.tpdo[n];
        if (!p.enabled() || !p.synchronous()) continue;
        TpdoState& s = tpdo_state_[n];
        CanFrame frame = encodeTpdo(n);
        if (p.transmission == 0) {  // acyclic synchronous: at the SYNC after a change
            if (s.sent && sameFrame(frame, s.last)) continue;
        } else if (++s.syncs < p.transmission) {
            continue;
        }
        s.syncs = 0;
        s.sent = true;
        s.last = frame;
        s.last_time = due;
        if (corrupt_next_ && n == 0) {
            frame.dlc = static_cast<std::uint8_t>(frame.dlc - 1);  // wrong length
            CanFrame stray = frame;
            stray.id = canopen::tpdoId(3, node_);  // TPDO4: not configured, unknown to the master
            sendAt(stray, due);
        }
        sendAt(frame, due);
    }
    corrupt_next_ = false;
}

// On change, no sooner than the inhibit time after the last one (then the value of that
// moment), and at least every event timer when one is set.
void Epos2Emulator::checkAsyncTpdos() noexcept {
    for (int n = 0; n < 4; ++n) {
        const epos2::PdoParameters& p = od_.tpdo[n];
        if (!p.enabled() || !p.asynchronous()) continue;
        TpdoState& s = tpdo_state_[n];
        const CanFrame frame = encodeTpdo(n);
        const bool changed = !s.sent || !sameFrame(frame, s.last);
        const bool timer =
            s.sent && p.event_timer_ms != 0 && now_ >= s.last_time + p.event_timer_ms * 1e-3 - 1e-9;
        s.pending = false;
        if (!changed && !timer) continue;
        if (s.sent && now_ < s.last_time + p.inhibit_100us * 1e-4 - 1e-9) {
            s.pending = true;  // onTimer() at the inhibit time's end
            continue;
        }
        s.sent = true;
        s.last = frame;
        s.last_time = now_;
        sendAt(frame, now_ + processing_time_);
    }
}

double Epos2Emulator::nextPdoTimer() const noexcept {
    double t = kNever;
    for (const Timed& f : transmit_) {
        if (f.used) t = std::min(t, f.due);
    }
    if (nmt_ != canopen::NmtState::Operational) return t;
    for (int n = 0; n < 4; ++n) {
        const epos2::PdoParameters& p = od_.tpdo[n];
        const TpdoState& s = tpdo_state_[n];
        if (!p.enabled() || !p.asynchronous() || !s.sent) continue;
        if (s.pending) t = std::min(t, s.last_time + p.inhibit_100us * 1e-4);
        if (p.event_timer_ms != 0) t = std::min(t, s.last_time + p.event_timer_ms * 1e-3);
    }
    return t;
}

void Epos2Emulator::sendAt(const CanFrame& frame, double due) noexcept {
    if (due <= now_ + 1e-12) {
        send(frame);
        return;
    }
    for (Timed& t : transmit_) {
        if (t.used) continue;
        t = {frame, due, true};
        return;
    }
    send(frame);  // the queue is full: now rather than never
}

// Due frames in the order they fell due (the same due: queued order).
void Epos2Emulator::flushDue(double now) noexcept {
    for (;;) {
        Timed* first = nullptr;
        for (Timed& t : transmit_) {
            if (!t.used || t.due > now + 1e-12) continue;
            if (first == nullptr || t.due < first->due) first = &t;
        }
        if (first == nullptr) return;
        first->used = false;
        send(first->frame);
    }
}

}  // namespace exo::hal
