#include "hal/epos2/epos2_emulator.h"

#include <cmath>
#include <numbers>

#include "hal/canopen/cob_id.h"
#include "hal/canopen/emcy.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal {
namespace {

// 0x1016 sub 1: the watched node in bits 16..23, the timeout (ms) in bits 0..15; node 0
// or timeout 0 switches the entry off (CiA 301).
int consumerNode(std::uint32_t entry) { return static_cast<int>((entry >> 16) & 0xFF); }
double consumerTimeout(std::uint32_t entry) { return (entry & 0xFFFF) * 1e-3; }
bool consumerEnabled(std::uint32_t entry) {
    return consumerNode(entry) >= 1 && consumerNode(entry) <= 127 && (entry & 0xFFFF) != 0;
}

}  // namespace

Epos2Emulator::Epos2Emulator(CanBus& bus, int node_id, int joint, EmulatedPlant& plant)
    : bus_(bus), node_(node_id), joint_(joint), plant_(plant), od_(node_id), sdo_(node_id, od_) {
    device_.powerUp();
    noted_state_ = device_.state();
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
    checkTimeouts();
    return handled;
}

void Epos2Emulator::checkTimeouts() noexcept {
    const double now = bus_.clock().now();
    if (now > now_) now_ = now;
    superviseMaster(now_);
    produceHeartbeat(now_);
}

void Epos2Emulator::produceHeartbeat(double now) noexcept {
    if (od_.heartbeat_producer_ms == 0 || heartbeat_lost_ || now < next_heartbeat_ - 1e-9) return;
    send(canopen::makeHeartbeatFrame(node_, nmt_));
    next_heartbeat_ = now + od_.heartbeat_producer_ms * 1e-3;
}

// The EPOS2's reaction to a heartbeat consumer timeout (a communication error): quick
// stop, then Fault with the power stage off, and the EMCY.
void Epos2Emulator::superviseMaster(double now) noexcept {
    if (!consumer_armed_ || now - master_last_ < consumerTimeout(consumer_entry_) - 1e-9) return;
    consumer_armed_ = false;  // watching again from the next heartbeat
    if (device_.state() == cia402::State::Fault) return;
    device_.quickStop();
    plant_.setTorqueEnabled(joint_, device_.torqueEnabled());
    refreshValues();
    od_.error_register |= 0x10;  // communication error
    enterFault(canopen::kEmcyHeartbeatError, true);
}

void Epos2Emulator::onMasterHeartbeat(double time) noexcept {
    master_last_ = time;
    consumer_armed_ = true;
    if (observer_ != nullptr) observer_->onMasterHeartbeat(node_, time);
}

void Epos2Emulator::noteState() noexcept {
    const cia402::State s = device_.state();
    if (s == noted_state_) return;
    if (observer_ != nullptr) observer_->onStateChanged(node_, noted_state_, s, now_);
    noted_state_ = s;
}

void Epos2Emulator::handle(const CanFrame& frame) noexcept {
    if (frame.error || frame.extended || frame.rtr) return;
    if (frame.timestamp > now_) now_ = frame.timestamp;
    // Did the master fall silent before this frame came? (A master back from a stall.)
    superviseMaster(frame.timestamp);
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
        if (od_.heartbeat_consumer != consumer_entry_) {  // a new entry: wait for a first one
            consumer_entry_ = od_.heartbeat_consumer;
            consumer_armed_ = false;
        }
    } else if (consumerEnabled(consumer_entry_) &&
               frame.id == canopen::heartbeatId(consumerNode(consumer_entry_))) {
        if (frame.dlc == 1) onMasterHeartbeat(frame.timestamp);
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
    noteState();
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
    produceHeartbeat(bus_.clock().now());
    if (nmt_ == canopen::NmtState::Operational && !sync_silent_) sendTpdos();
}

}  // namespace exo::hal
