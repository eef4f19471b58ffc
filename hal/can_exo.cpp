// CanExo's lifecycle (not real-time: SDO, may throw) and its safe state.
#include "hal/can_exo.h"

#include <algorithm>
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
#include "hal/epos2/homing_setup.h"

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

// Before anything is configured: the commissioned drive, homed since its power-on.
void CanExo::requireReady(int joint, canopen::SdoClient& sdo) {
    const std::uint32_t expected = expected_serials_[joint];
    if (purpose_ == CanPurpose::Session && expected != 0 &&
        identity_[joint].serial_number != expected) {
        throw std::runtime_error(fmt::format(
            "serial number 0x{:08X} is not the commissioned drive's (0x{:08X}): this station's "
            "commissioning record is for other drives. Commission this device (exorehab-cli "
            "device home, with no patient attached) before a session",
            identity_[joint].serial_number, expected));
    }
    const auto sw = static_cast<std::uint16_t>(sdo.readUnsigned(epos2::kStatusword, 0, 2));
    if (purpose_ == CanPurpose::Session && (sw & epos2::kStatusReferenced) == 0) {
        // An interface's name ("can0") says how to home it; the command line's emulated bench
        // powers up with each command, so it is homed in the same run (--home).
        const bool interface = bus_name_.find(' ') == std::string::npos;
        throw std::runtime_error(fmt::format(
            "the {} has not been homed since the drive's power-on (statusword 0x{:04X}: position "
            "not referenced), so its angle is not known. Home the device first, with no patient "
            "attached: on the Device page, or exorehab-cli device home --backend {}",
            kJointNames[joint], sw,
            interface ? "can:" + bus_name_
                      : std::string("can:IFACE (on the command line an emulated bench powers "
                                    "up with each command: add --home to the session's "
                                    "command)")));
    }
    referenced_[joint] = (sw & epos2::kStatusReferenced) != 0;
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
            requireReady(j, sdo);
            epos2::DriveSetup setup;
            setup.heartbeat = {config_.heartbeat_producer_ms, config_.master_node_id,
                               config_.master_heartbeat_timeout_ms};
            setup.layout = config_.pdo_layout;
            setup.direction = config_.joints[j].direction;
            setup.tpdo3_inhibit_100us = config_.tpdo3_inhibit_100us;
            setup.parameters =
                epos2::driveParametersFor(config_.joints[j], config_.software_limit_margin,
                                          purpose_ == CanPurpose::Session && referenced_[j]);
            epos2::configureDrive(sdo, setup);
            parameters_[j] = setup.parameters;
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
        } catch (const std::runtime_error& e) {
            throw std::runtime_error(fmt::format("{}: {}", driveName(j), e.what()));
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
    homing_joint_ = -1;
    in_use_ = {true, true};
    homing_ = HomingProgress{};
    for (int j = 0; j < kJoints; ++j) {
        channels_[j].driver = cia402::Driver(config_.enable_timeout_s);
    }
    counters_.reset();
    bus_dropped_seen_ = bus_.counters().dropped;
    fault_ = HardwareFault{};
    epoch_ = now_ = clock_.now();
    first_cycle_ = true;
    heartbeat_.start({config_.joints[0].node_id, config_.joints[1].node_id},
                     config_.heartbeat_consumer_timeout_ms * 1e-3, now_);
    state_ = HardwareState::Configured;
    primeFeedback();
}

// The drives answer the cycle before configure() returns, so the first reading is theirs and
// not the zeros of a channel that has heard nothing yet (a posture check would read the home).
void CanExo::primeFeedback() {
    constexpr int kMaxCycles = 20;
    for (int k = 0; k < kMaxCycles; ++k) {
        HardwareReading reading;
        read(reading);
        if (state_ == HardwareState::Error) {
            throw std::runtime_error(fmt::format("after the set-up: {}", fault_.message.data()));
        }
        if (channels_[0].have_position && channels_[1].have_position) {
            counters_.reset();
            bus_dropped_seen_ = bus_.counters().dropped;
            epoch_ = now_;
            first_cycle_ = true;
            return;
        }
    }
    const int silent = channels_[0].have_position ? 1 : 0;
    state_ = HardwareState::Unconfigured;
    throw std::runtime_error(
        fmt::format("{}: sent no TPDO in {} cycles after its start (is its PDO set-up right?)",
                    driveName(silent), kMaxCycles));
}

void CanExo::activate() {
    if (state_ != HardwareState::Configured) {
        throw std::runtime_error(fmt::format(
            "CAN exoskeleton: activate() needs the Configured state, not {}{}", stateName(state_),
            state_ == HardwareState::Error ? " (configure() clears the fault first)" : ""));
    }
    // The rest happens in the cycle, with the SYNC and our heartbeat running (stepSequences).
    for (int j = 0; j < kJoints; ++j) {
        Channel& c = channels_[j];
        c.in_use = homing_joint_ < 0 ? in_use_[j] : homing_joint_ == j;
        c.phase = c.in_use ? Phase::Enabling : Phase::Off;
        c.phase_since = now_;
        c.driver.setTarget(cia402::Target::OperationEnabled, now_);
    }
    if (homing_joint_ >= 0) {
        homing_ = HomingProgress{};
        homing_.joint = homing_joint_;
        homing_.stage = HomingProgress::Stage::Starting;
    }
    heartbeat_on_ = true;
    heartbeat_started_ = false;
    // The loop's first cycle may come long after configure()'s read (mlockall, the
    // thread's start): the TPDOs' silence counts from its SYNC, not from that read.
    first_cycle_ = true;
    state_ = HardwareState::Active;
}

double CanExo::enableTimeLimit() const noexcept {
    double release = 0.0;
    for (const DriveJointConfig& d : config_.joints) {
        release = std::max(release, d.brake_release_delay_s);
    }
    // The CiA 402 transitions, one cycle of the hold, the brake, and a cycle of slack.
    return config_.enable_timeout_s + release + 3.0 * dt_;
}

double CanExo::brakeEngageDelay() const noexcept {
    double delay = 0.0;
    for (const DriveJointConfig& d : config_.joints)
        delay = std::max(delay, d.brake_engage_delay_s);
    return delay;
}

void CanExo::engageBrake() noexcept {
    if (state_ != HardwareState::Active) return;
    for (int j = 0; j < kJoints; ++j) {
        Channel& c = channels_[j];
        if (c.phase == Phase::Off || c.phase == Phase::Engaging || c.phase == Phase::Engaged) {
            continue;
        }
        sendControl(j, cia402::kEnableOperation, false);
        c.phase = Phase::Engaging;
        c.phase_since = now_;
    }
}

void CanExo::deactivate() noexcept {
    if (state_ == HardwareState::Unconfigured) return;
    for (int j = 0; j < kJoints; ++j) {
        sendControl(j, cia402::kShutdown, false);
        sendSetpoint(j, 0);
        channels_[j].phase = Phase::Off;
    }
    if (state_ == HardwareState::Active) state_ = HardwareState::Configured;
}

void CanExo::prepareHoming(int joint) {
    if (state_ != HardwareState::Configured || purpose_ != CanPurpose::Commissioning || joint < 0 ||
        joint >= kJoints) {
        throw std::logic_error(
            "CAN exoskeleton: homing needs the Configured state, the "
            "commissioning purpose and a joint");
    }
    canopen::SdoClient sdo(bus_, config_.joints[joint].node_id, config_.sdo_timeout_s);
    try {
        epos2::enterHomingMode(sdo, epos2::homingParametersFor(config_.joints[joint]));
    } catch (const canopen::SdoError& e) {
        throw std::runtime_error(
            fmt::format("{}: homing could not be set up: {}", driveName(joint), e.what()));
    }
    homing_joint_ = joint;
}

void CanExo::finishHoming() {
    if (homing_joint_ < 0) return;
    const int joint = homing_joint_;
    homing_joint_ = -1;
    if (state_ == HardwareState::Active) deactivate();
    canopen::SdoClient sdo(bus_, config_.joints[joint].node_id, config_.sdo_timeout_s);
    try {
        epos2::enterCurrentMode(sdo);
    } catch (const canopen::SdoError& e) {
        throw std::runtime_error(fmt::format(
            "{}: could not go back to current mode after homing: {}", driveName(joint), e.what()));
    }
}

void CanExo::sendSetpoint(int joint, std::int16_t current_ma) noexcept {
    const std::uint32_t values[1] = {canopen::asRaw(current_ma, 16)};
    checkSend(transmit(epos2::kRpdo1SetpointMapping.encode(
        canopen::rpdoId(0, config_.joints[joint].node_id), values)));
}

void CanExo::sendControl(int joint, std::uint16_t controlword, bool brake_released) noexcept {
    const std::uint32_t values[2] = {controlword, brake_released ? epos2::kBrakeReleaseBit : 0u};
    checkSend(transmit(
        epos2::kRpdo2Mapping.encode(canopen::rpdoId(1, config_.joints[joint].node_id), values)));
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
    // Category 0: the power stage off and the brake commanded on, on arrival (RPDO2); the
    // synchronous setpoint at 0 mA too, so a later SYNC cannot bring the current back.
    if (state_ != HardwareState::Unconfigured) {
        for (int j = 0; j < kJoints; ++j) {
            const std::uint32_t control[2] = {cia402::kShutdown, 0u};
            transmit(epos2::kRpdo2Mapping.encode(canopen::rpdoId(1, config_.joints[j].node_id),
                                                 control));
            const std::uint32_t setpoint[1] = {0u};
            transmit(epos2::kRpdo1SetpointMapping.encode(
                canopen::rpdoId(0, config_.joints[j].node_id), setpoint));
            channels_[j].phase = Phase::Off;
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
