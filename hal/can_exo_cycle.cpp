// CanExo's real-time cycle: SYNC, TPDO collection, decoding, supervision, RPDOs.
// Everything here is noexcept and allocation-free.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "hal/can_exo.h"
#include "hal/canopen/cob_id.h"
#include "hal/canopen/emcy.h"
#include "hal/canopen/nmt.h"
#include "hal/epos2/drive_config.h"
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
    const int node = config_.joints[joint].node_id;
    if (f.id == canopen::tpdoId(0, node) || f.id == canopen::tpdoId(1, node) ||
        f.id == canopen::tpdoId(2, node)) {
        decodeFeedback(joint, f);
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
        if (emcy->error_code == epos2::kEmcyNegativeLimitSwitch ||
            emcy->error_code == epos2::kEmcyPositiveLimitSwitch) {
            // The drive's negative switch is the joint's low end when the motor turns with it.
            const bool low = (emcy->error_code == epos2::kEmcyNegativeLimitSwitch) ==
                             (config_.joints[joint].direction > 0);
            trip(FaultCode::DriveEmergency, joint, emcy->error_code,
                 "drive %s (node %d) stopped at the limit switch at the %s end of the joint's "
                 "travel (EMCY 0x%04X)",
                 kJointNames[joint], node, low ? "low" : "high", emcy->error_code);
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
        if (f.data[0] == static_cast<std::uint8_t>(canopen::NmtState::BootUp) &&
            f.timestamp >= nmt_started_at_[joint]) {
            trip(FaultCode::Communication, joint, 0,
                 "drive %s (node %d) restarted (boot-up message): it lost its power or was reset, "
                 "and with it its home; home the device again before the next session",
                 kJointNames[joint], node);
            return;
        }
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

// TPDO1 and 2 as the layout maps them, TPDO3 the digital inputs.
void CanExo::decodeFeedback(int joint, const CanFrame& f) noexcept {
    Channel& c = channels_[joint];
    const int node = config_.joints[joint].node_id;
    std::uint32_t values[canopen::PdoMapping::kMaxEntries];
    const bool compact = config_.pdo_layout == PdoLayout::Compact;
    const canopen::PdoMapping& tpdo1 = compact ? epos2::kTpdo1CompactMapping : epos2::kTpdo1Mapping;
    if (f.id == canopen::tpdoId(0, node)) {
        if (!tpdo1.decode(f, values)) {
            AtomicCanCounters::add(counters_.wrong_length);
            return;
        }
        c.statusword = static_cast<std::uint16_t>(values[0]);
        c.position = canopen::asSigned(values[1], 32);
        c.got_status_position = true;
        c.status_since_start = true;
        if (compact) {
            c.current = static_cast<std::int16_t>(canopen::asSigned(values[2], 16));
            c.got_velocity_current = true;
        }
    } else if (f.id == canopen::tpdoId(1, node) && !compact) {
        if (!epos2::kTpdo2Mapping.decode(f, values)) {
            AtomicCanCounters::add(counters_.wrong_length);
            return;
        }
        c.velocity = canopen::asSigned(values[0], 32);
        c.current = static_cast<std::int16_t>(canopen::asSigned(values[1], 16));
        c.got_velocity_current = true;
    } else if (f.id == canopen::tpdoId(2, node)) {
        if (!epos2::kTpdo3Mapping.decode(f, values)) {
            AtomicCanCounters::add(counters_.wrong_length);
            return;
        }
        c.inputs = static_cast<std::uint16_t>(values[0]);
    } else {
        AtomicCanCounters::add(counters_.unknown_frames);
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
        const double q = d.jointAngle(c.position);
        // The step allowed grows with the time since the last position (a stalled loop).
        const double periods = c.have_position ? std::max(1.0, (now_ - c.last_q_time) / dt_) : 1.0;
        // Homing attained: the drive's zero moved to its home, the counts with it.
        const bool rezeroed = j == homing_joint_ && c.got_status_position &&
                              (c.statusword & epos2::kStatusHomingAttained) != 0 &&
                              !homing_.have_index;
        if (j == homing_joint_ && c.got_status_position && c.have_position) {
            followHoming(j, c.last_counts);
        }
        if (c.got_status_position && c.have_position && !rezeroed &&
            std::abs(q - c.last_q) > d.max_position_step * periods) {
            trip(FaultCode::EncoderJump, j, static_cast<std::uint32_t>(c.position),
                 "drive %s (node %d): encoder jump of %.3f rad in %.1f period(s)", kJointNames[j],
                 d.node_id, q - c.last_q, periods);
        }
        if (c.got_status_position) {
            // Not across the re-zero: the counts jumped, the joint did not.
            if (config_.pdo_layout == PdoLayout::Compact && !rezeroed) estimateVelocity(j, q);
            c.last_q = q;
            c.last_q_time = now_;
            c.last_counts = c.position;
            c.have_position = true;
        }
        const cia402::State s = cia402::decodeStatusword(c.statusword);
        if (c.have_position && cia402::isFault(s)) {
            trip(FaultCode::DriveFault, j, c.statusword,
                 "drive %s (node %d): CiA 402 state '%s' (statusword 0x%04X)", kJointNames[j],
                 d.node_id, cia402::stateName(s), c.statusword);
        } else if (state_ == HardwareState::Active && c.status_since_start &&
                   c.phase != Phase::Enabling && c.phase != Phase::Off &&
                   s != cia402::State::OperationEnabled) {
            trip(FaultCode::DriveFault, j, c.statusword,
                 "drive %s (node %d): left 'Operation enabled' for '%s' (statusword 0x%04X)",
                 kJointNames[j], d.node_id, cia402::stateName(s), c.statusword);
        }
        out.q[j] = q;
        out.dq[j] = config_.pdo_layout == PdoLayout::Compact
                        ? c.velocity_estimate
                        : d.direction * c.velocity / d.rpmPerRadPerSecond();
        out.current[j] = d.direction * c.current * 1e-3;
        // What the drive measured (0x6078), as the joint torque it makes: the setpoint's
        // conversion inverted.
        out.torque_measured[j] = out.current[j] * d.torquePerAmp();
        out.statusword[j] = c.statusword;
        out.referenced[j] = (c.statusword & epos2::kStatusReferenced) != 0;
        // The drive's negative switch is the joint's low end when the motor turns with it.
        const bool negative = (c.inputs & (1u << epos2::kInputFunctionNegativeLimitSwitch)) != 0;
        const bool positive = (c.inputs & (1u << epos2::kInputFunctionPositiveLimitSwitch)) != 0;
        out.limit_low[j] = d.direction > 0 ? negative : positive;
        out.limit_high[j] = d.direction > 0 ? positive : negative;
    }
    const int lost = heartbeat_.expired(now_);
    if (lost >= 0) {
        trip(FaultCode::HeartbeatLost, lost, 0,
             "drive %s (node %d): heartbeat lost (none for %.0f ms, timeout %d ms)",
             kJointNames[lost], config_.joints[lost].node_id,
             (now_ - heartbeat_.lastHeartbeat(lost)) * 1e3, config_.heartbeat_consumer_timeout_ms);
    }
}

// compact: the velocity from two positions a SYNC apart, low-pass filtered as the drive's
// own estimate is (velocity_filter_hz). The first sample after a gap starts it afresh.
void CanExo::estimateVelocity(int joint, double q) noexcept {
    Channel& c = channels_[joint];
    const double elapsed = now_ - c.last_q_time;
    if (!c.have_position || elapsed <= 0.0 || elapsed > 4.0 * dt_) {
        c.velocity_estimate = 0.0;
        return;
    }
    const double raw = (q - c.last_q) / elapsed;
    const double alpha =
        1.0 - std::exp(-2.0 * std::numbers::pi * config_.velocity_filter_hz * elapsed);
    c.velocity_estimate += alpha * (raw - c.velocity_estimate);
}

void CanExo::stepSequences() noexcept {
    if (state_ != HardwareState::Active) return;
    for (int j = 0; j < kJoints; ++j) {
        Channel& c = channels_[j];
        const DriveJointConfig& d = config_.joints[j];
        switch (c.phase) {
            case Phase::Enabling: {
                if (!c.status_since_start) break;  // no statusword of this cycle yet
                const std::uint16_t cw = c.driver.update(c.statusword, now_);
                if (c.driver.reached()) {
                    c.phase = Phase::Holding;
                    c.phase_since = now_;
                } else if (c.driver.timedOut()) {
                    trip(FaultCode::DriveFault, j, c.statusword,
                         "drive %s (node %d): not enabled within %.0f ms (still '%s', statusword "
                         "0x%04X)",
                         kJointNames[j], d.node_id, config_.enable_timeout_s * 1e3,
                         cia402::stateName(c.driver.stuckIn()), c.statusword);
                    return;
                } else {
                    sendControl(j, cw, false);
                }
                break;
            }
            case Phase::Holding:
                // The hold's current has flowed for a cycle on the engaged brake: release it.
                sendControl(j, cia402::kEnableOperation, true);
                c.phase = Phase::Releasing;
                c.phase_since = now_;
                break;
            case Phase::Releasing:
                if (now_ - c.phase_since >= d.brake_release_delay_s - 1e-9) {
                    c.phase = Phase::Released;
                    if (j == homing_joint_) {
                        // The drive holds its position by itself: start its homing (bit 4).
                        sendControl(j, cia402::kEnableOperation | epos2::kControlHomingStart, true);
                        c.phase = Phase::Homing;
                        homing_.stage = HomingProgress::Stage::Running;
                        homing_.started_at = now_ - epoch_;
                    }
                }
                break;
            case Phase::Homing:
                stepHoming(j);
                if (state_ == HardwareState::Error) return;
                break;
            case Phase::Engaging:
                if (now_ - c.phase_since >= d.brake_engage_delay_s - 1e-9) {
                    c.phase = Phase::Engaged;
                }
                break;
            case Phase::Off:
            case Phase::Released:
            case Phase::Engaged:
            case Phase::Homed:
                break;
        }
    }
}

// The drive's statusword says where its homing is; a timeout is ours.
void CanExo::stepHoming(int joint) noexcept {
    Channel& c = channels_[joint];
    const DriveJointConfig& d = config_.joints[joint];
    if ((c.statusword & epos2::kStatusHomingError) != 0) {
        trip(FaultCode::DriveFault, joint, c.statusword,
             "drive %s (node %d): homing error (statusword 0x%04X, method %d %s): check the "
             "switch's wiring and the motor's direction",
             kJointNames[joint], d.node_id, c.statusword, d.homing_method,
             homingMethodName(d.homing_method));
        return;
    }
    if ((c.statusword & epos2::kStatusHomingAttained) != 0 &&
        (c.statusword & epos2::kStatusTargetReached) != 0) {
        c.phase = Phase::Homed;
        homing_.stage = HomingProgress::Stage::Attained;
        return;
    }
    if (now_ - c.phase_since > d.homing_timeout_s) {
        trip(FaultCode::DriveFault, joint, c.statusword,
             "drive %s (node %d): homing not attained within %.0f s (statusword 0x%04X)",
             kJointNames[joint], d.node_id, d.homing_timeout_s, c.statusword);
    }
}

// Where the homing joint turned back last (its switch, or its stop), and its home in the same
// counts: the TPDO that first says "attained" carries the drive's new zero, a cycle's motion
// past the last count before it.
void CanExo::followHoming(int joint, std::int32_t previous_counts) noexcept {
    Channel& c = channels_[joint];
    const double motion = static_cast<double>(c.position) - previous_counts;
    const bool attained = (c.statusword & epos2::kStatusHomingAttained) != 0;
    if (attained) {
        if (!homing_.have_index) {  // the first TPDO in the drive's new counts
            homing_.index_counts =
                previous_counts + static_cast<std::int32_t>(c.last_motion) - c.position;
            homing_.have_index = true;
        }
        return;
    }
    // The switch's edge as the drive leaves it (TPDO3): the reference of the switch methods.
    constexpr std::uint16_t kSwitches = (1u << epos2::kInputFunctionNegativeLimitSwitch) |
                                        (1u << epos2::kInputFunctionPositiveLimitSwitch);
    const bool on_switch = (c.inputs & kSwitches) != 0;
    if (c.homing_on_switch && !on_switch) {
        homing_.reference_counts = c.position;
        homing_.have_reference = true;
        homing_.reference_is_switch = true;
    }
    c.homing_on_switch = on_switch;
    // Without a switch (against a stop): where the drive turned back.
    if (!homing_.reference_is_switch && c.last_motion != 0.0 && motion != 0.0 &&
        (motion > 0.0) != (c.last_motion > 0.0)) {
        homing_.reference_counts = previous_counts;
        homing_.have_reference = true;
    }
    if (motion != 0.0) c.last_motion = motion;
}

BrakeState CanExo::brakeState() const noexcept {
    bool all_released = true;
    bool any_engaging = false;
    bool any_releasing = false;
    for (const Channel& c : channels_) {
        if (!c.in_use) continue;
        all_released = all_released && (c.phase == Phase::Released || c.phase == Phase::Homing ||
                                        c.phase == Phase::Homed);
        any_engaging = any_engaging || c.phase == Phase::Engaging;
        any_releasing = any_releasing || c.phase == Phase::Releasing || c.phase == Phase::Holding ||
                        c.phase == Phase::Enabling;
    }
    if (all_released) return BrakeState::Released;
    if (any_engaging) return BrakeState::Engaging;
    if (any_releasing) return BrakeState::Releasing;
    return BrakeState::Engaged;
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
    // The SYNC first: the cycle's time is when it left (on the emulated bench the clock
    // moves to the period's start as it is sent, as a paced loop wakes there). One time for
    // the whole cycle: the frames this cycle brings in are newer than it.
    const bool sync_sent = checkSend(transmit(canopen::makeSyncFrame()));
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
    if (sync_sent) collectFeedback();
    supervise(out);
    stepSequences();
    const std::uint64_t dropped = bus_.counters().dropped;
    if (dropped > bus_dropped_seen_) {
        AtomicCanCounters::add(counters_.queue_drops, dropped - bus_dropped_seen_);
        bus_dropped_seen_ = dropped;
    }
    out.time = now_ - epoch_;
    out.brake = brakeState();
    return state_ == HardwareState::Error ? HwStatus::Fault : HwStatus::Ok;
}

HwStatus CanExo::write(const Vec2& torque) noexcept {
    if (state_ == HardwareState::Error) return HwStatus::Fault;
    if (state_ != HardwareState::Active) return HwStatus::NotActive;
    if (!torque.allFinite()) {
        enterSafeState(FaultCode::NonFiniteCommand, "non-finite torque command");
        return HwStatus::Fault;
    }
    // Synchronous: the drives apply these at the next SYNC, both joints at once.
    for (int j = 0; j < kJoints; ++j) {
        const DriveJointConfig& d = config_.joints[j];
        const double amps = std::clamp(d.direction * torque[j] / d.torquePerAmp(), -d.current_limit,
                                       d.current_limit);
        sendSetpoint(j, static_cast<std::int16_t>(std::lround(amps * 1000.0)));
    }
    return state_ == HardwareState::Error ? HwStatus::Fault : HwStatus::Ok;
}

}  // namespace exo::hal
