// The emulated EPOS2's functions on its motor: the measured values in motor units, the
// digital inputs and what the drive does with them, the digital outputs and the brake's
// coil, the current it makes (current mode, homing), the statusword.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "hal/epos2/epos2_emulator.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal {
namespace {

constexpr std::uint16_t kNegativeSwitchBit = 1u << epos2::kInputFunctionNegativeLimitSwitch;
constexpr std::uint16_t kPositiveSwitchBit = 1u << epos2::kInputFunctionPositiveLimitSwitch;
constexpr std::uint8_t kManufacturerError = 0x80;

bool bit(std::uint16_t word, unsigned n) { return ((word >> n) & 1u) != 0; }

}  // namespace

// The EPOS2's "power enabled" states: the power stage is on.
bool Epos2Emulator::powered() const noexcept {
    const cia402::State s = device_.state();
    return s == cia402::State::SwitchedOn || s == cia402::State::OperationEnabled ||
           s == cia402::State::QuickStopActive;
}

// The written output current limit, and never more than the amplifier makes.
double Epos2Emulator::currentLimit() const noexcept {
    return std::min(od_.motor.output_current_ma * 1e-3,
                    plant_.params().actuators[joint_].current_limit);
}

// Input 1 is wired to the switch at the joint's low end, input 2 to the high end's; a
// functionality is active when its input's level, after its polarity, is.
std::uint16_t Epos2Emulator::inputFunctionalities() const noexcept {
    const bool nc = plant_.device().limit_switches_normally_closed;
    std::uint16_t state = 0;
    for (int n = 0; n < epos2::kDigitalInputs; ++n) {
        const bool contact =
            n == 0 ? plant_.lowSwitch(joint_) : n == 1 && plant_.highSwitch(joint_);
        const bool level = nc ? !contact : contact;
        const unsigned f = od_.inputs.function[n];
        if (level != bit(od_.inputs.polarity, f)) state |= static_cast<std::uint16_t>(1u << f);
    }
    return state;
}

// A limit switch the drive acts on faults it while powered, except in homing mode
// (there the switches are the method's references); the software position limits once
// the position is referenced to a home.
void Epos2Emulator::superviseInputs() noexcept {
    if (!powered() || od_.mode == epos2::kHomingMode) return;
    const std::uint16_t acting = inputFunctionalities() & od_.inputs.execution;
    if ((acting & kNegativeSwitchBit) != 0) {
        enterFault(epos2::kEmcyNegativeLimitSwitch, true);
        return;
    }
    if ((acting & kPositiveSwitchBit) != 0) {
        enterFault(epos2::kEmcyPositiveLimitSwitch, true);
        return;
    }
    const std::int32_t p = od_.values.position;
    if (referenced_ && od_.position_limit_min < od_.position_limit_max &&
        (p < od_.position_limit_min || p > od_.position_limit_max)) {
        od_.error_register |= kManufacturerError;
        enterFault(epos2::kEmcySoftwarePositionLimit, true);
    }
}

// Output n's level: its functionality's state (ready/fault: no fault; general purpose
// A..H: 0x2078 bits 15..8), masked, then its polarity; nothing without supply (the drive
// is reset at once after a power cycle: its outputs start from their power-on state).
// The brake's coil: outputs 1 and 2 in series.
void Epos2Emulator::updateOutputs() noexcept {
    auto level = [this](int n) {
        const unsigned f = od_.outputs.function[n];
        bool on = false;
        if (f == epos2::kOutputFunctionReadyFault) {
            on = !cia402::isFault(device_.state());
        } else if (f >= 8) {
            on = bit(od_.outputs.state, f);
        }
        on = on && bit(od_.outputs.mask, f);
        return on != bit(od_.outputs.polarity, f);
    };
    plant_.setBrakeCoil(joint_, level(0) && level(1), now_);
}

void Epos2Emulator::driveMotor() noexcept {
    const bool enabled = device_.torqueEnabled();
    double amps = 0.0;
    internal_limit_ = false;
    if (enabled && od_.mode == epos2::kCurrentMode) {
        const double limit = currentLimit();
        amps = od_.current_setpoint * 1e-3;
        if (std::abs(amps) > limit) {
            amps = std::clamp(amps, -limit, limit);
            internal_limit_ = true;
        }
    } else if (enabled && od_.mode == epos2::kHomingMode) {
        amps = homing_current_;
    }
    // Other modes hold no torque here: we emulate current and homing mode only.
    plant_.setTorqueEnabled(joint_, enabled, now_);
    plant_.setMotorCurrent(joint_, amps, now_);
}

void Epos2Emulator::stepHoming() noexcept {
    const double angle = plant_.motorAngle(joint_);
    if (od_.mode != epos2::kHomingMode || !device_.torqueEnabled()) {
        homing_current_ = 0.0;
        return;
    }
    homing_.ready();  // enabled in homing mode: standstill until a start
    HomingSample s;
    s.motor_angle = angle;
    s.motor_velocity = plant_.motorVelocity(joint_);
    const std::uint16_t f = inputFunctionalities();
    s.negative_switch = (f & kNegativeSwitchBit) != 0;
    s.positive_switch = (f & kPositiveSwitchBit) != 0;
    s.index_passed = encoder_.indexBetween(last_motor_angle_, angle, s.index_angle);
    const JointActuator& a = plant_.params().actuators[joint_];
    const HomingDrive d{plant_.jointInertia(joint_), a.gear_ratio, a.torquePerAmp(),
                        currentLimit()};
    homing_current_ = homing_.step(s, d, plant_.dt());
    double index = 0.0;
    if (homing_.takeReference(index)) {
        // Zero position = home position + home offset (CiA 402): the home reads the
        // home position (0x2081) minus the offset.
        encoder_.reference(index, od_.homing.home_position - od_.homing.home_offset);
        referenced_ = true;
    }
    driveMotor();
}

std::uint16_t Epos2Emulator::statusword() const noexcept {
    std::uint16_t sw = device_.statusword();
    if (referenced_) sw |= epos2::kStatusReferenced;
    if (internal_limit_) sw |= epos2::kStatusInternalLimit;
    if (od_.mode == epos2::kHomingMode) sw |= homing_.statusBits();
    return sw;
}

void Epos2Emulator::refreshValues() noexcept {
    constexpr double kRpmPerRadPerSecond = 60.0 / (2.0 * std::numbers::pi);
    od_.values.statusword = statusword();
    od_.values.position = encoder_.counts(plant_.motorAngle(joint_));
    od_.values.velocity =
        static_cast<std::int32_t>(std::lround(plant_.motorVelocity(joint_) * kRpmPerRadPerSecond));
    od_.values.current =
        static_cast<std::int16_t>(std::lround(plant_.appliedCurrent(joint_) * 1000.0));
    od_.values.inputs = inputFunctionalities() & od_.inputs.mask;
    noteState();
}

}  // namespace exo::hal
