#pragma once
// How the two drives are reached and how joint units map to motor units, plus the
// communication supervision (resources/config/drives.yaml).
#include <array>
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
    double current_limit = 12.0;      // A
    double max_position_step = 0.05;  // rad per control period: more is an encoder jump

    double torquePerAmp() const { return torque_constant * gear_ratio * efficiency; }
    double countsPerRadian() const;
    double rpmPerRadPerSecond() const;
};

struct DriveConfig {
    // Node ids 1 and 2; the units of the default plant (PlantParams{}).
    std::array<DriveJointConfig, kJoints> joints{{{1, 160.0, 2000.0, 0.0302, 0.72, 12.0, 0.05},
                                                  {2, 100.0, 2000.0, 0.0302, 0.72, 12.0, 0.05}}};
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
    double sdo_timeout_s = 0.1;
    double state_transition_timeout_s = 0.5;  // every CiA 402 transition
    std::string log_interface = "can0";       // name written in the candump log

    // Throws std::invalid_argument naming the first bad field.
    void validate() const;
};

// The drive parameters that match a plant's actuators and sensor (what the emulator uses).
DriveConfig driveConfigFor(const PlantParams& plant);

// Reads drives.yaml; keys not given keep the values of `base`. Unknown keys are errors.
DriveConfig loadDriveConfig(const std::string& path, const DriveConfig& base);

}  // namespace exo::hal
