#pragma once
// How the two drives are reached and how joint units map to motor units, plus the
// communication supervision (resources/config/drives.yaml).
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/math/types.h"
#include "core/model/plant_params.h"

namespace exo::hal {

struct DriveJointConfig {
    int node_id = 1;
    double gear_ratio = 160.0;                     // motor revolutions per joint revolution
    double encoder_counts_per_motor_rev = 2000.0;  // quadrature counts
    double torque_constant = 0.0302;               // N m / A, motor side
    double efficiency = 0.72;
    double current_limit = 12.0;            // A: the setpoint's clamp and 0x6410 sub 2
    double continuous_current_limit = 6.0;  // A: 0x6410 sub 1 (the motor's thermal rating)
    double max_position_step = 0.05;        // rad per control period: more is an encoder jump
    // The transmission (hal/README.md): q = direction * counts / counts_per_radian +
    // home_angle, the same direction on velocity, current and setpoint.
    int direction = 1;        // +1, or -1 for a motor wired the other way round
    double home_angle = 0.0;  // rad: the joint's angle at the drive's home (its index pulse)
    // The device's range (rad): the posture check and the drive's software limits
    // (0x607D, this plus software_limit_margin).
    double position_min = -0.5;
    double position_max = 2.6;
    // Homing (0x6060 = 6), in joint units where the drive has motor units.
    int homing_method = 1;  // 0x6098: 1/2 switch + index, -1/-2 stop + index, 33/34 index
    double homing_switch_speed = 0.25;      // rad/s, 0x6099 sub 1
    double homing_zero_speed = 0.05;        // rad/s, 0x6099 sub 2
    double homing_acceleration = 2.0;       // rad/s^2, 0x609A
    double homing_current_threshold = 3.0;  // A, 0x2080 (methods -1/-2)
    double homing_timeout_s = 40.0;
    // The holding brake's delays from its datasheet: the enable sequence waits the release
    // delay before the controller's torque, a normal stop the engage delay before the
    // current goes off. At least the brake's real delays.
    double brake_release_delay_s = 0.030;
    double brake_engage_delay_s = 0.020;

    double torquePerAmp() const { return torque_constant * gear_ratio * efficiency; }
    double countsPerRadian() const;
    double rpmPerRadPerSecond() const;
    // The transmission both ways.
    double jointAngle(std::int32_t counts) const {
        return direction * counts / countsPerRadian() + home_angle;
    }
    double countsAt(double q) const { return (q - home_angle) * countsPerRadian() / direction; }
};

// The PDOs of the cycle (hal/README.md): classic (TPDO1 statusword + position, TPDO2 velocity +
// current) or compact (TPDO1 statusword + position + current; velocity from the position).
enum class PdoLayout { Classic, Compact };
const char* pdoLayoutName(PdoLayout layout);

struct DriveConfig {
    DriveConfig();
    // Node ids 1 and 2; the units and range of the default plant (PlantParams{}).
    std::array<DriveJointConfig, kJoints> joints{};
    int bitrate = 1000000;  // bit/s of the bus: the budget below and the emulated wire
    PdoLayout pdo_layout = PdoLayout::Compact;
    // The most of a control period the cycle's frames may take on the wire, worst-case bit
    // stuffing included (hal/canopen/bus_budget.h says why 0.6).
    double bus_load_limit = 0.6;
    double velocity_filter_hz = 50.0;        // compact: the velocity derived from the position
    double enable_timeout_s = 0.2;           // CiA 402 to operation enabled, in the cycle
    double software_limit_margin = 0.15;     // rad beyond position_min/max: 0x607D
    int tpdo3_inhibit_100us = 10;            // the limit switches' TPDO3: at most every 1 ms
    int heartbeat_producer_ms = 10;          // written to each drive's 0x1017
    int heartbeat_consumer_timeout_ms = 30;  // master side
    // The master's own heartbeat, sent from the real-time cycle (a stalled loop stops it)
    // with COB-ID 0x700 + master_node_id. 127 is the top of the CANopen node range, far
    // from the drives' 1 and 2. The drives consume it (0x1016 sub 1 = node << 16 | timeout)
    // and fault (EMCY 0x8130, current off) when it stops for master_heartbeat_timeout_ms.
    int master_node_id = 127;
    int master_heartbeat_ms = 10;
    int master_heartbeat_timeout_ms = 50;
    int missing_tpdo_cycles = 3;  // consecutive cycles without TPDOs -> fault
    double tpdo_wait_s = 0.0005;  // after SYNC, how long to wait for the TPDOs
    // The drive's time from a SYNC to its TPDOs, which the bus budget assumes (maxon publishes
    // no figure: measure it on the bench, candump -t on the SYNC and the TPDOs).
    double sync_response_s = 0.00015;
    double sdo_timeout_s = 0.1;
    double state_transition_timeout_s = 0.5;  // every CiA 402 transition
    std::string log_interface = "can0";       // name written in the candump log

    // Throws std::invalid_argument naming the first bad field.
    void validate() const;
};

// The EPOS2's homing methods (0x6098) we support, by number or by name (negative-limit-switch,
// positive-limit-switch, positive-stop, negative-stop, index-negative, index-positive).
bool isHomingMethod(int method);
const char* homingMethodName(int method);
std::optional<int> parseHomingMethod(const std::string& text);

// The default device (as resources/config/drives.yaml has it, and the emulated bench is): the
// elbow's motor turns the joint the other way round; both joints home at their low ends' limit
// switches (the shoulder's motor-negative switch, the elbow's motor-positive one), on the
// index pulse 0.40 and 0.45 of a motor turn past the switch; the joints' angles there.
inline constexpr int kDefaultDirection[kJoints] = {1, -1};
inline constexpr int kDefaultHomingMethod[kJoints] = {1, 2};
inline constexpr double kDefaultHomeAngle[kJoints] = {-0.624292, -0.111726};

// The drive parameters that match a plant's actuators and sensor (what the emulator uses).
DriveConfig driveConfigFor(const PlantParams& plant);

// Reads drives.yaml; keys not given keep the values of `base`. Unknown keys are errors.
DriveConfig loadDriveConfig(const std::string& path, const DriveConfig& base);

}  // namespace exo::hal
