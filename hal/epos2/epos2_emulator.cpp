#include "hal/epos2/epos2_emulator.h"

#include <cmath>
#include <numbers>

#include "hal/canopen/cob_id.h"
#include "hal/canopen/emcy.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal {

Epos2Emulator::Epos2Emulator(CanBus& bus, int node_id, int joint, EmulatedPlant& plant)
    : bus_(bus), node_(node_id), joint_(joint), plant_(plant), od_(node_id), sdo_(node_id, od_) {
    device_.powerUp();
    refreshValues();
}

double Epos2Emulator::time() const noexcept {
    return syncs_ <= 1 ? 0.0 : static_cast<double>(syncs_ - 1) * plant_.dt();
}

void Epos2Emulator::send(const CanFrame& frame) noexcept { bus_.send(frame); }

bool Epos2Emulator::serviceOneFrame() noexcept {
    CanFrame frame;
    if (bus_.receive(frame, 0.0) != CanStatus::Ok) return false;
    handle(frame);
    return true;
}

int Epos2Emulator::serviceAll() noexcept {
    int handled = 0;
    while (serviceOneFrame()) ++handled;
    return handled;
}

void Epos2Emulator::handle(const CanFrame& frame) noexcept {
    if (frame.error || frame.extended || frame.rtr) return;
    if (frame.id == canopen::kNmtId) {
        onNmt(frame);
    } else if (frame.id == canopen::kSyncId) {
        onSync();
    } else if (frame.id == canopen::sdoRequestId(node_)) {
        if (nmt_ == canopen::NmtState::Stopped) return;
        CanFrame response;
        if (sdo_.handle(frame, response)) send(response);
        if (od_.controlword_written) {
            od_.controlword_written = false;
            applyControlword(od_.controlword);
        }
    } else if (nmt_ == canopen::NmtState::Operational) {
        onRpdo(frame);
    }
}

void Epos2Emulator::onNmt(const CanFrame& frame) noexcept {
    if (frame.dlc != 2 || (frame.data[1] != 0 && frame.data[1] != node_)) return;
    switch (static_cast<canopen::NmtCommand>(frame.data[0])) {
        case canopen::NmtCommand::Start:
            nmt_ = canopen::NmtState::Operational;
            break;
        case canopen::NmtCommand::Stop:
            nmt_ = canopen::NmtState::Stopped;
            break;
        case canopen::NmtCommand::EnterPreOperational:
            nmt_ = canopen::NmtState::PreOperational;
            break;
        case canopen::NmtCommand::ResetNode:
        case canopen::NmtCommand::ResetCommunication:
            nmt_ = canopen::NmtState::PreOperational;
            send(canopen::makeHeartbeatFrame(node_, canopen::NmtState::BootUp));
            break;
    }
    od_.pre_operational = nmt_ == canopen::NmtState::PreOperational;
}

void Epos2Emulator::applyControlword(std::uint16_t controlword) noexcept {
    const bool was_fault = device_.state() == cia402::State::Fault;
    device_.onControlword(controlword);
    if (was_fault && device_.state() != cia402::State::Fault) {
        od_.error_register = 0;
        send(canopen::encodeEmcy(node_, 0x0000, 0));  // error reset
    }
    plant_.setTorqueEnabled(joint_, device_.torqueEnabled() && od_.mode == epos2::kCurrentMode);
    refreshValues();
}

void Epos2Emulator::onRpdo(const CanFrame& frame) noexcept {
    for (const epos2::PdoParameters& p : od_.rpdo) {
        if (!p.enabled() || frame.id != (p.cob_id & 0x7FF)) continue;
        std::uint32_t values[canopen::PdoMapping::kMaxEntries];
        if (!p.mapping.decode(frame, values)) {
            send(canopen::encodeEmcy(node_, 0x8210, 0x11));  // PDO length error; not a fault
            return;
        }
        for (int i = 0; i < p.mapping.size(); ++i) od_.writeMapped(p.mapping.entry(i), values[i]);
        od_.controlword_written = false;
        applyControlword(od_.controlword);
        plant_.setCurrent(joint_, od_.current_setpoint * 1e-3);
        return;
    }
}

void Epos2Emulator::enterFault(std::uint16_t emcy_code, bool send_emcy) noexcept {
    device_.raiseFault();
    od_.error_register |= 0x01;
    plant_.setTorqueEnabled(joint_, false);
    if (send_emcy) send(canopen::encodeEmcy(node_, emcy_code, od_.error_register));
    refreshValues();
}

void Epos2Emulator::inject(EmulatedFault fault) noexcept {
    switch (fault) {
        case EmulatedFault::HeartbeatLoss:
            heartbeat_lost_ = true;
            break;
        case EmulatedFault::EmcyOverCurrent:
            od_.error_register |= 0x02;  // current
            enterFault(canopen::kEmcyOverCurrent, true);
            break;
        case EmulatedFault::EmcyFollowingError:
            od_.error_register |= 0x20;  // device profile specific
            enterFault(canopen::kEmcyFollowingError, true);
            break;
        case EmulatedFault::DriveFault:
            enterFault(canopen::kEmcyGeneric, false);
            break;
        case EmulatedFault::SyncSilence:
            sync_silent_ = true;
            break;
        case EmulatedFault::CorruptFrame:
            corrupt_next_ = true;
            break;
        case EmulatedFault::EncoderJump: {
            // A quarter turn of the joint, in motor encoder counts.
            const auto& a = plant_.params().actuators[joint_];
            position_offset_ += static_cast<std::int32_t>(
                plant_.params().sensor.encoder_counts_per_motor_rev * a.gear_ratio / 4.0);
            refreshValues();
            break;
        }
        case EmulatedFault::BusOff:
            break;
    }
}

bool Epos2Emulator::schedule(EmulatedFault fault, double at) noexcept {
    for (Scheduled& s : scheduled_) {
        if (s.pending) continue;
        s = {fault, at, true};
        return true;
    }
    return false;
}

void Epos2Emulator::refreshValues() noexcept {
    const JointActuator& a = plant_.params().actuators[joint_];
    const double counts_per_rad = plant_.params().sensor.encoder_counts_per_motor_rev *
                                  a.gear_ratio / (2.0 * std::numbers::pi);
    const double rpm_per_rad_s = a.gear_ratio * 60.0 / (2.0 * std::numbers::pi);
    const Measurement& m = plant_.measured();
    od_.values.statusword = device_.statusword();
    od_.values.position =
        static_cast<std::int32_t>(std::lround(m.q[joint_] * counts_per_rad)) + position_offset_;
    od_.values.velocity = static_cast<std::int32_t>(std::lround(m.dq[joint_] * rpm_per_rad_s));
    od_.values.current =
        static_cast<std::int16_t>(std::lround(plant_.appliedCurrent(joint_) * 1000.0));
}

void Epos2Emulator::sendTpdos() noexcept {
    for (int n = 0; n < 4; ++n) {
        const epos2::PdoParameters& p = od_.tpdo[n];
        if (!p.enabled() || p.transmission == 0 || p.transmission > 240) continue;
        std::uint32_t values[canopen::PdoMapping::kMaxEntries]{};
        for (int i = 0; i < p.mapping.size(); ++i) od_.readMapped(p.mapping.entry(i), values[i]);
        CanFrame frame = p.mapping.encode(p.cob_id & 0x7FF, values);
        if (corrupt_next_ && n == 0) {
            frame.dlc = static_cast<std::uint8_t>(frame.dlc - 1);  // wrong length
            CanFrame stray = frame;
            stray.id = canopen::tpdoId(3, node_);  // TPDO4: not configured, unknown to the master
            send(stray);
        }
        send(frame);
    }
    corrupt_next_ = false;
}

void Epos2Emulator::onSync() noexcept {
    ++syncs_;
    const double now = time();
    for (Scheduled& s : scheduled_) {
        if (s.pending && now >= s.at - 1e-9) {
            s.pending = false;
            inject(s.fault);
        }
    }
    plant_.onSync(syncs_);
    refreshValues();
    // The heartbeat runs on the bus's clock, as the master's consumer does, and goes out
    // before the TPDOs: a master that stalled sees a live drive's heartbeat in the same
    // cycle as its first TPDOs after the stall (a real drive's would already be queued).
    const double clock_now = bus_.clock().now();
    if (od_.heartbeat_producer_ms > 0 && !heartbeat_lost_ && clock_now >= next_heartbeat_ - 1e-9) {
        send(canopen::makeHeartbeatFrame(node_, nmt_));
        next_heartbeat_ = clock_now + od_.heartbeat_producer_ms * 1e-3;
    }
    if (nmt_ == canopen::NmtState::Operational && !sync_silent_) sendTpdos();
}

}  // namespace exo::hal
