#pragma once
// Commissioning a device with no patient attached (issue 26): for each joint the direction
// check (core/runtime/direction_probe.h) and the drive's own homing, then the arm moved to the
// device's rest posture (the paper's 0, 45 degrees), where a patient is attached. Once per
// drive power-on: `exorehab-cli device home`, the Device page, or `--home` before a session on
// can-emulated (whose drives power up with each command). What it found is the commissioning
// record (db/device_repository.h keeps it per station).
#include <array>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/runtime/command_mailbox.h"
#include "hal/epos2/epos2_setup.h"
#include "hal/hardware_backend.h"
#include "services/session/run_request.h"

namespace exo::services {

struct JointCommissioning {
    int joint = 0;
    hal::epos2::DriveIdentity identity;
    hal::epos2::DriveParameters parameters;  // as written and read back
    int direction = 1;                       // drives.yaml's
    // The checks: the motor against its encoder (+1 agrees, -1 leads swapped, 0 no motion),
    // then the transmission against gravity at home (-1 also when that is reversed).
    int measured_direction = 0;
    double direction_response = 0.0;  // 1/(kg m^2)
    double gravity_motion_rad = 0.0;  // the fall at home, as the master counted it
    std::string homing_method;
    bool homed = false;
    double homing_time_s = 0.0;
    // From where the drive turned back (its switch, or the stop) to its home (the index), in
    // the joint's rad and in motor turns; near 0 or near 1 turn the index is ambiguous.
    double switch_to_index_rad = 0.0;
    double switch_to_index_turns = 0.0;
    double home_angle = 0.0;  // rad, drives.yaml's
};

struct CommissioningRecord {
    std::string backend;
    bool ok = false;
    std::string outcome;  // "homed", or what stopped it, in plain words
    std::array<std::optional<JointCommissioning>, kJoints> joints;
    bool moved_to_rest = false;
    Vec2 rest_posture = Vec2::Zero();  // rad, where the arm ended
    std::vector<std::string> warnings;

    nlohmann::json toJson() const;
};

struct CommissioningOptions {
    std::optional<int> joint;  // one joint only (--joint); both by default
    bool realtime = false;     // paced by the wall clock (always on a real interface)
    bool move_to_rest = true;
};

// Runs on `backend` (a CAN backend: `can` set), whose hardware may be in any state; leaves it
// Configured (done) or in Error (the record says why). Throws std::invalid_argument for a
// backend without CAN drives; any other failure is in the record (ok false), never a throw.
CommissioningRecord commissionDevice(hal::HardwareBackend& backend, const ResolvedRun& device,
                                     const CommissioningOptions& options, CommandMailbox& commands);

}  // namespace exo::services
