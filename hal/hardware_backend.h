#pragma once
// The hardware a session runs against, by name: "sim" (SimulatedExo), "can-emulated"
// (CanExo over the virtual bus, two emulated EPOS2 drives on the simulated plant) or
// "can:IFACE" (CanExo over SocketCAN). For the CAN backends every frame the master
// sends or receives can be recorded for a candump log.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/hardware/exo_hardware.h"
#include "core/hardware/fault_injector.h"
#include "core/model/plant_choice.h"
#include "hal/can/can_counters.h"
#include "hal/can/candump_log.h"
#include "hal/epos2/drive_config.h"
#include "hal/epos2/emulated_device.h"

namespace exo::hal {

struct HardwareBackendOptions {
    std::string name = "sim";
    // can-emulated: the bench powers up with nobody strapped in (commissioning first); the
    // plant's subject is attached later (HardwareBackend::attach_subject).
    bool without_subject = false;
    DriveConfig drives;                   // CAN backends: nodes, units, supervision
    EmulatedDevice device;                // can-emulated: the emulated bench's truth
    bool record_frames = false;           // CAN backends: fill `frames`
    std::size_t ring_capacity = 1 << 16;  // frames between two drains
};

class CanExo;

struct HardwareBackend {
    std::shared_ptr<void> owner;  // keeps the bus, drives and hardware alive
    ExoHardware* hardware = nullptr;
    CanExo* can = nullptr;  // the CAN backends: the master itself (commissioning, identities)
    // can-emulated: straps a (simulated) patient in or takes them out, where the arm is: the
    // bench is commissioned with nobody in it. Empty on the other backends.
    std::function<void(const SubjectSpec&)> attach_subject;
    // can-emulated: the emulated arm's true angles (rad), which the master must find by
    // homing: for tests and diagnostics only. Empty on the other backends.
    std::function<Vec2()> true_posture;
    FaultInjector* injector = nullptr;  // can-emulated only
    CanFrameRing* frames = nullptr;     // when recording
    std::string interface_name;         // for the candump log
    // CAN backends: the master's counters since configure(), any thread, during and
    // after the session (queue_drops includes frames the candump ring dropped); empty
    // for sim. Valid while `owner` lives.
    std::function<CanCounters()> can_counters;
};

// The CAN backends emulate or drive the exoskeleton (PlantKind::Exo) only.
// Throws std::invalid_argument for an unknown name, std::runtime_error when the
// transport cannot be opened (e.g. no SocketCAN support in the kernel). `dt` is the
// control period (session.period). can:IFACE first takes the interface's lock
// (hal/can/interface_lock.h), held while `owner` lives: a second CAN master on this
// machine throws std::runtime_error naming the holder, before the bus is opened; sim and
// can-emulated take none (simulated sessions may run side by side). Clocks: can:IFACE
// measures its CAN timeouts on CLOCK_MONOTONIC; can-emulated on the emulated drives' time
// (frames take their bit time, a SYNC no sooner than a period after the last). The
// can-emulated arm starts where options.device says it was at power-on, not at
// `start_position` (sim only): the session starts where the arm is.
HardwareBackend makeHardwareBackend(const HardwareBackendOptions& options, const PlantChoice& plant,
                                    double dt, std::uint64_t seed, const Vec2& start_position);

}  // namespace exo::hal
