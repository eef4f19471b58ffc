#pragma once
// The EPOS2's homing mode (0x6060 = 6) as the drive runs it by itself: its own velocity
// loop (PI on the motor's speed, motor current within the current limit, against
// gravity and friction) moving the motor through the method's phases, one control
// period per SYNC. Methods (0x6098): 1 / 2 to the negative / positive limit switch at
// the switch-search speed, back at the zero-search speed until it releases, on to the
// first index pulse; -1 / -2 against the mechanical stop (positive / negative) at the
// switch-search speed until |current| exceeds the threshold (0x2080), back to the first
// index; 33 / 34 at the zero-search speed to the first index in the negative / positive
// direction; 35 the present position. Home = that index (position): the drive takes
// it as its reference there and returns to it (CiA 402: it does not move the home
// offset; the offset only shifts the position's zero), then holds it.
// Ends in error, holding zero speed with the power stage on: the other limit switch
// during a switch search, or the motor blocked (current at its limit, no speed, for
// kBlockedTime) before the method's condition: the stop without the expected switch.
#include <cstdint>

#include "hal/epos2/epos2_object_dictionary.h"

namespace exo::hal {

struct HomingSample {
    double motor_angle = 0.0;      // rad, the encoder's
    double motor_velocity = 0.0;   // rad/s, the measured speed
    bool negative_switch = false;  // the limit switch functionalities' state (0x2071 bits 0, 1)
    bool positive_switch = false;
    bool index_passed = false;  // an index pulse between the last sample and this one
    double index_angle = 0.0;   // rad: where
};

// What the velocity loop is tuned for: the joint's inertia now and the drive train.
struct HomingDrive {
    double joint_inertia = 0.1;   // kg m^2
    double gear_ratio = 1.0;      // motor turns per joint turn
    double torque_per_amp = 1.0;  // N m at the joint per motor A
    double current_limit = 1.0;   // A
};

class Epos2Homing {
  public:
    // Idle: not in control; Ready: enabled in homing mode, not started (holds zero speed).
    enum class Phase : std::uint8_t {
        Idle,
        Ready,
        Search,
        Leave,
        Index,
        ToHome,
        Attained,
        Halted,
        Error
    };
    static constexpr double kBlockedTime = 0.1;  // s

    // Controlword bit 4's rising edge in "Operation enabled".
    void start(const epos2::HomingParameters& p, double motor_angle) noexcept;
    // Halt (bit 8) or bit 4 back to 0: to zero speed, not attained (a new start needed).
    void interrupt() noexcept;
    // The drive left homing (disabled, another mode, a fault): nothing runs.
    void stop() noexcept;
    // Enabled in homing mode: the drive holds zero speed until a start.
    void ready() noexcept;

    // One control period: the motor current for it (A).
    double step(const HomingSample& s, const HomingDrive& d, double dt) noexcept;
    // Once, in the period the home was found: true with the index's motor angle.
    bool takeReference(double& motor_angle) noexcept;

    Phase phase() const noexcept { return phase_; }
    bool running() const noexcept { return phase_ != Phase::Idle; }
    // Statusword bits 10 (target reached), 12 (attained), 13 (error), homing mode only.
    std::uint16_t statusBits() const noexcept;

  private:
    double targetSpeed(const HomingSample& s) noexcept;
    void advance(const HomingSample& s, double current, const HomingDrive& d, double dt) noexcept;
    void find(const HomingSample& s) noexcept;

    Phase phase_ = Phase::Idle;
    std::int8_t method_ = 0;
    double direction_ = 0.0;     // +1 / -1: the phase's motor direction
    double switch_speed_ = 0.0;  // rad/s (motor)
    double zero_speed_ = 0.0;
    double acceleration_ = 0.0;  // rad/s^2
    double threshold_ = 0.0;     // A
    double home_ = 0.0;          // rad: the index found
    bool reference_due_ = false;
    double speed_ref_ = 0.0;  // rad/s: the ramped speed command
    double integral_ = 0.0;   // A
    double last_current_ = 0.0;
    double blocked_for_ = 0.0;  // s
    bool stopped_ = true;
};

}  // namespace exo::hal
