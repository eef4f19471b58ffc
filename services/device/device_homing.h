#pragma once
// Homing a station's device, the one way `exorehab-cli device home` and the Device page do it:
// the drives of the named backend (or the bench the caller holds), nobody in the device, and
// commissionDevice on them, paced on a real interface. Around it the caller checks the user's
// role (records::requireCommissioning), asks that nobody is in the device, and keeps the record
// (records::recordCommissioning): those differ between a terminal and a dialog.
#include <memory>
#include <optional>
#include <string>

#include "core/runtime/command_mailbox.h"
#include "hal/hardware_backend.h"
#include "services/device/commissioning.h"
#include "services/session/run_request.h"

namespace exo::services {

struct HomingRequest {
    std::string backend;      // can:IFACE or can-emulated
    std::string drives_path;  // a drive config instead of the plant's defaults
    std::string config_path;  // the session config (its safety limits); empty: the built-in
    std::optional<int> joint;
    // can-emulated, a bench powered up for this homing: where its arm is (rad).
    std::optional<Vec2> power_on_posture;
    // A bench the caller holds (the GUI's emulated bench, services/device/emulated_bench.h)
    // instead of drives powered up for this homing.
    std::shared_ptr<hal::HardwareBackend> held;
    // Paced by the wall clock on the emulated bench too (the GUI's, watched as it moves); a
    // real interface is always paced.
    bool paced = false;
};

// The device alone: its run with nobody in it, under `config_path` (empty: the built-in config).
ResolvedRun deviceRun(const std::string& config_path = "");

// Throws std::invalid_argument, naming the backends that have drives, when `backend` has none.
void requireDriveBackend(const std::string& backend);

// Runs the homing (blocking: seconds, paced on a real interface). Throws
// std::invalid_argument for a backend without drives or a posture given for real drives, and
// std::runtime_error when the drives cannot be opened; what the homing itself found, success
// or not, is in the record. `commands`: an emergency stop there ends it at once.
CommissioningRecord homeDevice(const HomingRequest& request, CommandMailbox& commands);

}  // namespace exo::services
