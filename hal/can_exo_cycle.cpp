// CanExo's real-time cycle: SYNC, TPDO collection, decoding, supervision, RPDOs.
// Everything here is noexcept and allocation-free.
#include <algorithm>
#include <cmath>

#include "hal/can_exo.h"
#include "hal/canopen/cob_id.h"
#include "hal/canopen/emcy.h"
#include "hal/canopen/nmt.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal {
namespace {

constexpr std::uint8_t kCanErrorBusOff = 0x40;  // SocketCAN CAN_ERR_BUSOFF class bit

}  // namespace

int CanExo::jointOfNode(int node) const noexcept {
    for (int j = 0; j < kJoints; ++j) {
        if (config_.joints[j].node_id == node) return j;
    }
    return -1;
}

void CanExo::dispatch(const CanFrame& f) noexcept {
    if (f.error) {
        AtomicCanCounters::add(counters_.error_frames);
        if ((f.id & kCanErrorBusOff) != 0)
            trip(FaultCode::BusOff, -1, f.id, "CAN controller bus-off");
        return;
    }
    const int joint = f.extended || f.rtr ? -1 : jointOfNode(canopen::nodeOf(f.id));
    if (f.id == canopen::kSyncId || f.id == canopen::kNmtId) return;  // our own kind of traffic
    if (joint < 0) {
        AtomicCanCounters::add(counters_.unknown_frames);
        return;
    }
    Channel& c = channels_[joint];
    const int node = config_.joints[joint].node_id;
    std::uint32_t values[canopen::PdoMapping::kMaxEntries];
    if (f.id == canopen::tpdoId(0, node)) {
        if (!epos2::kTpdo1Mapping.decode(f, values)) {
            AtomicCanCounters::add(counters_.wrong_length);
            return;
        }
        c.statusword = static_cast<std::uint16_t>(values[0]);
        c.position = canopen::asSigned(values[1], 32);
        c.got_status_position = true;
        c.status_since_start = true;
    } else if (f.id == canopen::tpdoId(1, node)) {
        if (!epos2::kTpdo2Mapping.decode(f, values)) {
            AtomicCanCounters::add(counters_.wrong_length);
            return;
        }
        c.velocity = canopen::asSigned(values[0], 32);
        c.current = static_cast<std::int16_t>(canopen::asSigned(values[1], 16));
        c.got_velocity_current = true;
    } else if (f.id == canopen::emcyId(node)) {
        const auto emcy = canopen::decodeEmcy(f);
        if (!emcy) {
            AtomicCanCounters::add(counters_.wrong_length);
            return;
        }
        AtomicCanCounters::add(counters_.emcy);
        if (emcy->isErrorReset() || state_ == HardwareState::Unconfigured) return;
        if (emcy->error_code == canopen::kEmcyHeartbeatError) {
            // The drive stopped by itself: it missed our heartbeat (the loop stalled).
            trip(FaultCode::DriveEmergency, joint, emcy->error_code,
                 "drive %s (node %d) faulted: heartbeat of the master lost (EMCY 0x%04X)",
                 kJointNames[joint], node, emcy->error_code);
            return;
        }
        trip(FaultCode::DriveEmergency, joint, emcy->error_code,
             "drive %s (node %d): EMCY 0x%04X %s (error register 0x%02X)", kJointNames[joint], node,
             emcy->error_code, canopen::emcyErrorText(emcy->error_code), emcy->error_register);
    } else if (f.id == canopen::heartbeatId(node)) {
        if (f.dlc != 1) {
            AtomicCanCounters::add(counters_.wrong_length);
            return;
        }
        heartbeat_.onHeartbeat(node, f.data[0], f.timestamp);
        const bool in_flight_at_start =
            f.timestamp < nmt_started_at_[joint] + config_.heartbeat_producer_ms * 1e-3;
        if (f.data[0] != static_cast<std::uint8_t>(canopen::NmtState::Operational) &&
            !in_flight_at_start) {
            trip(FaultCode::Communication, joint, f.data[0], "drive %s (node %d): NMT state %s",
                 kJointNames[joint], node, canopen::nmtStateName(f.data[0]));
        }
    } else if (f.id != canopen::sdoResponseId(node)) {
        AtomicCanCounters::add(
            counters_.unknown_frames);  // a late SDO answer is expected traffic; others are not
    }
}

void CanExo::collectFeedback() noexcept {
    for (Channel& c : channels_) c.got_status_position = c.got_velocity_current = false;
    auto complete = [this] {
        for (const Channel& c : channels_) {
            if (!c.got_status_position || !c.got_velocity_current) return false;
        }
        return true;
    };
    const double deadline = now_ + config_.tpdo_wait_s;
    bool waiting = true;
    for (;;) {
        CanFrame frame;
        // Once the TPDOs are in, only what is already queued (EMCY, heartbeats) is read.
        const CanStatus status = bus_.receive(frame, waiting ? deadline : 0.0);
        if (status == CanStatus::Ok) {
            if (!frame.error) AtomicCanCounters::add(counters_.frames_received);
            dispatch(frame);
            if (waiting && complete()) waiting = false;
            continue;
        }
        if (status == CanStatus::BusOff) {
            trip(FaultCode::BusOff, -1, 0, "CAN bus-off (or interface down) while receiving");
        } else if (status != CanStatus::WouldBlock) {
            trip(FaultCode::Communication, -1, 0, "CAN transport error while receiving");
        }
        return;
    }
}

// Feedback missing for longer than missing_tpdo_cycles periods of the bus clock trips,
// however few cycles that took (a stalled loop) or however many (a fast one).
void CanExo::superviseFeedback(int j) noexcept {
    Channel& c = channels_[j];
    if (c.got_status_position && c.got_velocity_current) {
        c.missing_cycles = 0;
        c.last_feedback = now_;
        return;
    }
    AtomicCanCounters::add(counters_.missed_feedback);
    ++c.missing_cycles;
    const double silent = now_ - c.last_feedback;
    const double limit = config_.missing_tpdo_cycles * dt_;
    if (silent >= limit - 1e-9) {
        trip(FaultCode::MissingFeedback, j, static_cast<std::uint32_t>(c.missing_cycles),
             "drive %s (node %d): no TPDOs for %d cycles (%.1f ms, limit %.1f ms)", kJointNames[j],
             config_.joints[j].node_id, c.missing_cycles, silent * 1e3, limit * 1e3);
    }
}

void CanExo::supervise(HardwareReading& out) noexcept {
    for (int j = 0; j < kJoints; ++j) {
        Channel& c = channels_[j];
        const DriveJointConfig& d = config_.joints[j];
        superviseFeedback(j);
        const double q = c.position / d.countsPerRadian();
        // The step allowed grows with the time since the last position (a stalled loop).
        const double periods = c.have_position ? std::max(1.0, (now_ - c.last_q_time) / dt_) : 1.0;
        if (c.got_status_position && c.have_position &&
            std::abs(q - c.last_q) > d.max_position_step * periods) {
            trip(FaultCode::EncoderJump, j, static_cast<std::uint32_t>(c.position),
                 "drive %s (node %d): encoder jump of %.3f rad in %.1f period(s)", kJointNames[j],
                 d.node_id, q - c.last_q, periods);
        }
        if (c.got_status_position) {
            c.last_q = q;
            c.last_q_time = now_;
            c.have_position = true;
        }
        const cia402::State s = cia402::decodeStatusword(c.statusword);
        if (c.have_position && cia402::isFault(s)) {
            trip(FaultCode::DriveFault, j, c.statusword,
                 "drive %s (node %d): CiA 402 state '%s' (statusword 0x%04X)", kJointNames[j],
                 d.node_id, cia402::stateName(s), c.statusword);
        } else if (state_ == HardwareState::Active && c.status_since_start &&
                   s != cia402::State::OperationEnabled) {
            trip(FaultCode::DriveFault, j, c.statusword,
                 "drive %s (node %d): left 'Operation enabled' for '%s' (statusword 0x%04X)",
                 kJointNames[j], d.node_id, cia402::stateName(s), c.statusword);
        }
        out.q[j] = q;
        out.dq[j] = c.velocity / d.rpmPerRadPerSecond();
        out.current[j] = c.current * 1e-3;
        // What the drive measured (0x6078), as the joint torque it makes: the setpoint's
        // conversion inverted.
        out.torque_measured[j] = out.current[j] * d.torquePerAmp();
        out.statusword[j] = c.statusword;
    }
    const int lost = heartbeat_.expired(now_);
    if (lost >= 0) {
        trip(FaultCode::HeartbeatLost, lost, 0,
             "drive %s (node %d): heartbeat lost (none for %.0f ms, timeout %d ms)",
             kJointNames[lost], config_.joints[lost].node_id,
             (now_ - heartbeat_.lastHeartbeat(lost)) * 1e3, config_.heartbeat_consumer_timeout_ms);
    }
}

// While enabled, and after a fault found then (the loop still cycles: the master lives).
// Due every master_heartbeat_ms of the bus clock, with half a control period of slack
// so that a cycle a hair early does not push it a whole period later; after a stall the
// next one is a period after this one. A heartbeat the queue refused is tried next cycle.
void CanExo::produceHeartbeat() noexcept {
    if (!heartbeat_on_ || state_ == HardwareState::Unconfigured ||
        state_ == HardwareState::Configured)
        return;
    const double period = config_.master_heartbeat_ms * 1e-3;
    if (heartbeat_started_ && now_ < next_master_heartbeat_ - 0.5 * dt_) return;
    if (!checkSend(transmit(master_heartbeat_))) return;
    next_master_heartbeat_ = heartbeat_started_ ? next_master_heartbeat_ + period : now_ + period;
    if (next_master_heartbeat_ <= now_) next_master_heartbeat_ = now_ + period;
    heartbeat_started_ = true;
}

HwStatus CanExo::read(HardwareReading& out) noexcept {
    if (state_ == HardwareState::Unconfigured) return HwStatus::NotActive;
    // One time for the whole cycle: the frames this cycle brings in are newer than it.
    now_ = clock_.now();
    // The grace for the TPDOs starts with the first SYNC after configure() and again
    // with the loop's first, after activate().
    if (first_cycle_) {
        for (Channel& c : channels_) {
            c.last_feedback = now_;
            c.status_since_start = false;
        }
        first_cycle_ = false;
    }
    produceHeartbeat();
    if (checkSend(transmit(canopen::makeSyncFrame()))) collectFeedback();
    supervise(out);
    const std::uint64_t dropped = bus_.counters().dropped;
    if (dropped > bus_dropped_seen_) {
        AtomicCanCounters::add(counters_.queue_drops, dropped - bus_dropped_seen_);
        bus_dropped_seen_ = dropped;
    }
    out.time = now_ - epoch_;
    return state_ == HardwareState::Error ? HwStatus::Fault : HwStatus::Ok;
}

HwStatus CanExo::write(const Vec2& torque) noexcept {
    if (state_ == HardwareState::Error) return HwStatus::Fault;
    if (state_ != HardwareState::Active) return HwStatus::NotActive;
    if (!torque.allFinite()) {
        enterSafeState(FaultCode::NonFiniteCommand, "non-finite torque command");
        return HwStatus::Fault;
    }
    for (int j = 0; j < kJoints; ++j) {
        const DriveJointConfig& d = config_.joints[j];
        const double amps =
            std::clamp(torque[j] / d.torquePerAmp(), -d.current_limit, d.current_limit);
        sendRpdo(j, cia402::kEnableOperation,
                 static_cast<std::int16_t>(std::lround(amps * 1000.0)));
    }
    return state_ == HardwareState::Error ? HwStatus::Fault : HwStatus::Ok;
}

}  // namespace exo::hal
