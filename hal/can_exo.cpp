// CanExo's lifecycle (not real-time: SDO, may throw) and its safe state.
#include "hal/can_exo.h"

#include <cstdarg>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "hal/canopen/cob_id.h"
#include "hal/canopen/nmt.h"
#include "hal/canopen/other_master.h"
#include "hal/canopen/pdo_mapping.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal {
namespace {

// A CiA 402 transition takes a few SDO round trips; this many means no progress, also
// on a clock that does not move while the drive answers (the emulated backend's).
constexpr int kMaxStateMachineRounds = 10000;

const char* stateName(HardwareState s) {
    switch (s) {
        case HardwareState::Unconfigured:
            return "Unconfigured";
        case HardwareState::Configured:
            return "Configured";
        case HardwareState::Active:
            return "Active";
        case HardwareState::Error:
            return "Error";
    }
    return "?";
}

}  // namespace

CanExo::CanExo(CanBus& bus, const DriveConfig& config, double dt, std::string bus_name)
    : bus_(bus), bus_name_(std::move(bus_name)), clock_(bus.clock()), config_(config), dt_(dt) {
    config_.validate();
    master_heartbeat_ =
        canopen::makeHeartbeatFrame(config_.master_node_id, canopen::NmtState::Operational);
    if (!(dt > 0.0)) throw std::invalid_argument("CAN exoskeleton: the control period must be > 0");
}

std::string CanExo::driveName(int joint) const {
    return fmt::format("drive {} (node {})", kJointNames[joint], config_.joints[joint].node_id);
}

Vec2 CanExo::torqueLimits() const noexcept {
    Vec2 limits;
    for (int j = 0; j < kJoints; ++j) {
        limits[j] = config_.joints[j].torquePerAmp() * config_.joints[j].current_limit;
    }
    return limits;
}

// Walks the drive's CiA 402 state machine by SDO, one transition per round trip,
// driven by the statusword it reads back.
void CanExo::runStateMachine(int joint, cia402::Target target) {
    canopen::SdoClient sdo(bus_, config_.joints[joint].node_id, config_.sdo_timeout_s);
    cia402::Driver driver(config_.state_transition_timeout_s);
    driver.setTarget(target, clock_.now());
    for (int round = 0; round < kMaxStateMachineRounds; ++round) {
        const auto sw = static_cast<std::uint16_t>(sdo.readUnsigned(epos2::kStatusword, 0, 2));
        const std::uint16_t cw = driver.update(sw, clock_.now());
        if (driver.reached()) return;
        if (driver.timedOut()) {
            throw std::runtime_error(fmt::format(
                "{}: CiA 402 transition timed out: still in '{}' after {:.2f} s (statusword "
                "0x{:04X})",
                driveName(joint), cia402::stateName(driver.stuckIn()), driver.transitionTimeout(),
                sw));
        }
        sdo.writeU16(epos2::kControlword, 0, cw);
    }
    throw std::runtime_error(
        fmt::format("{}: CiA 402 state machine made no progress in {} SDO "
                    "round trips (still in '{}')",
                    driveName(joint), kMaxStateMachineRounds, cia402::stateName(driver.state())));
}

// Before anything is sent: our own frames never come back to us, so whatever master
// traffic arrives is someone else's.
void CanExo::requireOnlyMaster() {
    bus_.setFilters(nullptr, 0);
    const double window = 2.0 * config_.master_heartbeat_ms * 1e-3;
    const std::array<int, 2> drives = {config_.joints[0].node_id, config_.joints[1].node_id};
    const canopen::OtherMasterSeen seen =
        canopen::listenForOtherMaster(bus_, window, config_.master_node_id, drives, bus_name_);
    if (!seen.seen()) return;
    throw std::runtime_error(fmt::format(
        "another CANopen master is active: {}; nothing was sent. One master per bus: stop the "
        "other master (another PC or program on {}), then start again",
        canopen::describeOtherMaster(seen, config_.master_node_id, window, bus_name_), bus_name_));
}

void CanExo::configureDrives() {
    for (int j = 0; j < kJoints; ++j) {
        const int node = config_.joints[j].node_id;
        try {
            if (bus_.send(canopen::makeNmtFrame(canopen::NmtCommand::EnterPreOperational, node)) !=
                CanStatus::Ok) {
                throw std::runtime_error("cannot send NMT enter-pre-operational (CAN bus error)");
            }
            canopen::SdoClient sdo(bus_, node, config_.sdo_timeout_s);
            identity_[j] = epos2::readIdentity(sdo);
            epos2::configureDrive(sdo, {config_.heartbeat_producer_ms, config_.master_node_id,
                                        config_.master_heartbeat_timeout_ms});
            sdo.writeU16(epos2::kCurrentModeSetpoint, 0, 0);
            runStateMachine(j, cia402::Target::ReadyToSwitchOn);
            if (bus_.send(canopen::makeNmtFrame(canopen::NmtCommand::Start, node)) !=
                CanStatus::Ok) {
                throw std::runtime_error("cannot send NMT start (CAN bus error)");
            }
            nmt_started_at_[j] = clock_.now();
        } catch (const canopen::SdoError& e) {
            throw std::runtime_error(
                fmt::format("{}: configuration failed: {}", driveName(j), e.what()));
        }
    }
}

void CanExo::configure() {
    if (state_ == HardwareState::Active) deactivate();
    heartbeat_.stop();
    heartbeat_on_ = false;
    try {
        requireOnlyMaster();
        configureDrives();
    } catch (...) {
        // Not configured; a fault stays until a configure() succeeds.
        if (state_ != HardwareState::Error) state_ = HardwareState::Unconfigured;
        throw;
    }
    channels_ = {};
    counters_.reset();
    bus_dropped_seen_ = bus_.counters().dropped;
    fault_ = HardwareFault{};
    epoch_ = now_ = clock_.now();
    first_cycle_ = true;
    heartbeat_.start({config_.joints[0].node_id, config_.joints[1].node_id},
                     config_.heartbeat_consumer_timeout_ms * 1e-3, now_);
    state_ = HardwareState::Configured;
}

void CanExo::activate() {
    if (state_ != HardwareState::Configured) {
        throw std::runtime_error(fmt::format(
            "CAN exoskeleton: activate() needs the Configured state, not {}{}", stateName(state_),
            state_ == HardwareState::Error ? " (configure() clears the fault first)" : ""));
    }
    for (int j = 0; j < kJoints; ++j) {
        try {
            runStateMachine(j, cia402::Target::OperationEnabled);
        } catch (const std::exception& e) {
            deactivate();  // a drive already enabled goes back off
            throw std::runtime_error(
                fmt::format("{}: enabling failed: {}", driveName(j), e.what()));
        }
    }
    heartbeat_on_ = true;
    heartbeat_started_ = false;
    // The loop's first cycle may come long after configure()'s read (mlockall, the
    // thread's start): the TPDOs' silence counts from its SYNC, not from that read.
    first_cycle_ = true;
    state_ = HardwareState::Active;
}

void CanExo::deactivate() noexcept {
    if (state_ == HardwareState::Unconfigured) return;
    for (int j = 0; j < kJoints; ++j) sendRpdo(j, cia402::kShutdown, 0);
    if (state_ == HardwareState::Active) state_ = HardwareState::Configured;
}

void CanExo::sendRpdo(int joint, std::uint16_t controlword, std::int16_t current_ma) noexcept {
    const std::uint32_t values[2] = {controlword, canopen::asRaw(current_ma, 16)};
    const CanFrame frame =
        epos2::kRpdo1Mapping.encode(canopen::rpdoId(0, config_.joints[joint].node_id), values);
    checkSend(transmit(frame));
}

// Sends and counts; no supervision (the safe state uses it too).
CanStatus CanExo::transmit(const CanFrame& frame) noexcept {
    const CanStatus status = bus_.send(frame);
    if (status == CanStatus::Ok) {
        AtomicCanCounters::add(counters_.frames_sent);
    } else if (status == CanStatus::WouldBlock) {
        AtomicCanCounters::add(counters_.queue_drops);  // the transmit queue is full
    }
    return status;
}

// False when the frame did not go out; bus-off trips the hardware.
bool CanExo::checkSend(CanStatus status) noexcept {
    if (status == CanStatus::Ok) return true;
    if (status == CanStatus::WouldBlock) return false;
    if (status == CanStatus::BusOff) {
        trip(FaultCode::BusOff, -1, 0, "CAN bus-off (or interface down) while sending");
    } else {
        trip(FaultCode::Communication, -1, 0, "CAN transport error while sending");
    }
    return false;
}

void CanExo::enterSafeState(FaultCode code, const char* reason) noexcept {
    // Zero current and amplifiers off ("shutdown"); the brakes engage with them.
    if (state_ != HardwareState::Unconfigured) {
        for (int j = 0; j < kJoints; ++j) {
            const std::uint32_t values[2] = {cia402::kShutdown, 0};
            transmit(
                epos2::kRpdo1Mapping.encode(canopen::rpdoId(0, config_.joints[j].node_id), values));
        }
    }
    if (code == FaultCode::None) {
        if (state_ == HardwareState::Active) state_ = HardwareState::Configured;
        return;
    }
    if (state_ == HardwareState::Error) return;  // the first reason stays
    fault_ = HardwareFault{};
    fault_.code = code;
    fault_.time = now_ - epoch_;
    std::snprintf(fault_.message.data(), fault_.message.size(), "%s", reason);
    state_ = HardwareState::Error;
}

void CanExo::trip(FaultCode code, int joint, std::uint32_t detail, const char* format,
                  ...) noexcept {
    if (state_ == HardwareState::Error) return;
    std::array<char, 160> text{};
    va_list args;
    va_start(args, format);
    std::vsnprintf(text.data(), text.size(), format, args);
    va_end(args);
    enterSafeState(code, text.data());
    fault_.joint = joint;
    fault_.detail = detail;
}

}  // namespace exo::hal
