#include "hal/epos2/epos2_emulator.h"

#include <algorithm>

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

// Error register: generic (bit 0), and bit 7 for the EPOS2's own 0xFFxx codes.
constexpr std::uint8_t kManufacturerError = 0x80;

}  // namespace

Epos2Emulator::Epos2Emulator(CanBus& bus, int node_id, int joint, EmulatedPlant& plant)
    : bus_(bus),
      node_(node_id),
      joint_(joint),
      plant_(plant),
      od_(node_id, plant.device(), joint),
      sdo_(node_id, od_),
      encoder_(plant.params().sensor.encoder_counts_per_motor_rev,
               plant.device().joints[joint].index_angle),
      processing_time_(plant.device().processing_time_s) {
    device_.powerUp();
    noted_state_ = device_.state();
    encoder_.powerOn(plant_.motorAngle(joint_));
    last_motor_angle_ = plant_.motorAngle(joint_);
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

void Epos2Emulator::checkTimeouts() noexcept { runTimers(bus_.clock().now()); }

double Epos2Emulator::nextTimerTime() const noexcept {
    double t = nextPdoTimer();
    if (od_.heartbeat_producer_ms != 0 && !heartbeat_lost_) t = std::min(t, next_heartbeat_);
    if (consumer_armed_) t = std::min(t, master_last_ + consumerTimeout(consumer_entry_));
    return t;
}

void Epos2Emulator::onTimer(double time) noexcept { runTimers(time); }

// Everything due by `now`, in the order a drive would do it: what it queued earlier
// goes out first.
void Epos2Emulator::runTimers(double now) noexcept {
    if (now > now_) now_ = now;
    flushDue(now_);
    superviseMaster(now_);
    produceHeartbeat(now_);
    if (nmt_ == canopen::NmtState::Operational) checkAsyncTpdos();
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
    driveMotor();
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
    // What fell due before this frame came happens first (a master back from a stall
    // finds the drive faulted).
    runTimers(frame.timestamp);
    if (frame.id == canopen::kNmtId) {
        onNmt(frame);
    } else if (frame.id == canopen::kSyncId) {
        onSync();
    } else if (frame.id == canopen::sdoRequestId(node_)) {
        if (nmt_ == canopen::NmtState::Stopped) return;
        CanFrame response;
        if (sdo_.handle(frame, response)) send(response);
        afterWrite();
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
    const canopen::NmtState before = nmt_;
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
            // The firmware restarts: the application's state as at power-on, counting
            // from here (the power stage off meanwhile).
            resetApplication();
            return;
        case canopen::NmtCommand::ResetCommunication:
            resetCommunication();
            send(canopen::makeHeartbeatFrame(node_, canopen::NmtState::BootUp));
            return;
    }
    od_.pre_operational = nmt_ == canopen::NmtState::PreOperational;
    if (nmt_ != before) {
        // Event-driven TPDOs start afresh in operational (their first goes out at once);
        // synchronous ones count SYNCs from here.
        tpdo_state_ = {};
        for (Latched& l : latched_) l.pending = false;
        if (nmt_ == canopen::NmtState::Operational) checkAsyncTpdos();
    }
}

// Everything a written object may change: the controlword's transition, the mode, the
// outputs (the brake), the inputs' configuration, the motor's current.
void Epos2Emulator::afterWrite() noexcept {
    if (od_.mode != last_mode_) {
        if (last_mode_ == epos2::kHomingMode) homing_.stop();
        last_mode_ = od_.mode;
    }
    if (od_.controlword_written) {
        od_.controlword_written = false;
        applyControlword(od_.controlword);
    } else {
        driveMotor();
        updateOutputs();
        superviseInputs();
        refreshValues();
    }
    if (nmt_ == canopen::NmtState::Operational) checkAsyncTpdos();
}

void Epos2Emulator::applyControlword(std::uint16_t cw) noexcept {
    const bool was_fault = device_.state() == cia402::State::Fault;
    device_.onControlword(cw);
    if (was_fault && device_.state() != cia402::State::Fault) {
        od_.error_register = 0;
        send(canopen::encodeEmcy(node_, 0x0000, 0));  // error reset
    }
    const bool enabled = device_.state() == cia402::State::OperationEnabled;
    if (od_.mode == epos2::kHomingMode && enabled) {
        const bool start_edge = (cw & epos2::kControlHomingStart) != 0 &&
                                (last_controlword_ & epos2::kControlHomingStart) == 0;
        const bool start_dropped = (cw & epos2::kControlHomingStart) == 0 &&
                                   (last_controlword_ & epos2::kControlHomingStart) != 0;
        if ((cw & epos2::kControlHalt) != 0 || start_dropped) {
            homing_.interrupt();
        } else if (start_edge) {
            referenced_ = false;  // a new homing: the old reference is gone
            homing_.start(od_.homing, plant_.motorAngle(joint_));
        }
    }
    if (!enabled) homing_.stop();
    last_controlword_ = cw;
    driveMotor();
    updateOutputs();
    superviseInputs();
    refreshValues();
}

void Epos2Emulator::enterFault(std::uint16_t emcy_code, bool send_emcy) noexcept {
    device_.raiseFault();
    od_.error_register |= 0x01;
    if ((emcy_code & 0xFF00) == 0xFF00) od_.error_register |= kManufacturerError;
    homing_.stop();
    driveMotor();
    updateOutputs();  // ready/fault off: the brake's coil too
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
            encoder_.jump(static_cast<std::int64_t>(
                plant_.params().sensor.encoder_counts_per_motor_rev * a.gear_ratio / 4.0));
            refreshValues();
            break;
        }
        case EmulatedFault::PowerCycle:
            resetApplication();
            break;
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

void Epos2Emulator::resetCommunication() noexcept {
    od_.resetCommunication();
    nmt_ = canopen::NmtState::PreOperational;
    od_.pre_operational = true;
    consumer_entry_ = 0;
    consumer_armed_ = false;
    next_heartbeat_ = 0.0;
    tpdo_state_ = {};
    latched_ = {};
    for (Timed& t : transmit_) t.used = false;
    sdo_.reset();
}

// Supply lost and back (or the firmware restarted): power stage and outputs off at once,
// the dictionary as at power-on, the CiA 402 machine from the start, counting from the
// motor's angle now, no home; then the boot-up message, pre-operational.
void Epos2Emulator::resetApplication() noexcept {
    plant_.setTorqueEnabled(joint_, false, now_);
    plant_.setMotorCurrent(joint_, 0.0, now_);
    plant_.setBrakeCoil(joint_, false, now_);
    od_ = epos2::Epos2ObjectDictionary(node_, plant_.device(), joint_);
    resetCommunication();
    device_.powerUp();
    homing_.stop();
    homing_current_ = 0.0;
    referenced_ = false;
    internal_limit_ = false;
    last_controlword_ = 0;
    last_mode_ = od_.mode;
    heartbeat_lost_ = sync_silent_ = corrupt_next_ = false;
    encoder_.powerOn(plant_.motorAngle(joint_));
    last_motor_angle_ = plant_.motorAngle(joint_);
    send(canopen::makeHeartbeatFrame(node_, canopen::NmtState::BootUp));
    driveMotor();
    updateOutputs();
    refreshValues();
}

// At the SYNC: the plant moves on a period, the drive samples, supervises, answers with
// the samples (after its processing time), then acts for the coming period: the homing
// loop and the synchronous RPDOs received since the last SYNC.
void Epos2Emulator::onSync() noexcept {
    ++syncs_;
    const double now = time();
    for (Scheduled& s : scheduled_) {
        if (s.pending && now >= s.at - 1e-9) {
            s.pending = false;
            inject(s.fault);
        }
    }
    plant_.onSync(syncs_, now_);
    refreshValues();
    superviseInputs();
    const bool operational = nmt_ == canopen::NmtState::Operational;
    if (operational && !sync_silent_) sendSyncTpdos();
    stepHoming();
    last_motor_angle_ = plant_.motorAngle(joint_);
    if (operational) applyLatchedRpdos();
    refreshValues();
    if (operational) checkAsyncTpdos();
}

}  // namespace exo::hal
