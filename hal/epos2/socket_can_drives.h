#pragma once
// The two emulated EPOS2 drives and the simulated plant behind them on a SocketCAN
// interface: the bench stand-in of `drive-emulator`, a process of its own that a master
// (`run --backend can:IFACE`, the GUI) drives as it would the real bench. One socket per
// drive, filtered by the kernel to NMT, SYNC, the drive's own COB-IDs and the master's
// heartbeat. Time is the drives' own: CLOCK_MONOTONIC (the sockets' receive timestamps);
// serve() wakes on a frame, at the drives' next timer (the TPDOs their processing time
// after a SYNC, the heartbeats) and at least every millisecond, so the heartbeat
// consumer's timeout is seen within about a millisecond of falling due whether or not
// the master sends anything. The plant advances one control period per SYNC, as on the
// in-process bus (the drives sample and apply on SYNC). The EmulatedDevice is the
// bench's truth (wiring, index, switches, brakes, processing time, power-on posture);
// its bitrate is the interface's business, not ours.
#include <array>
#include <atomic>
#include <memory>
#include <string>

#include "hal/can/socket_can_bus.h"
#include "hal/epos2/drive_config.h"
#include "hal/epos2/emulated_plant.h"
#include "hal/epos2/emulator_log.h"
#include "hal/epos2/epos2_emulator.h"

namespace exo::hal {

class SocketCanDrives {
  public:
    // Throws std::runtime_error when the interface cannot be opened (the reason named).
    SocketCanDrives(const std::string& interface_name, const PlantParams& plant,
                    const SubjectSpec& subject, double dt, std::uint64_t seed,
                    const EmulatedDevice& device, const DriveConfig& drives);

    // Serves the drives until `stop` is set (a signal handler may set it); every state
    // change, master heartbeat and the plant's torque go to `log` when given.
    void serve(const std::atomic<bool>& stop, EmulatorLog* log);

    Epos2Emulator& drive(int joint) noexcept { return *drives_[joint]; }
    const EmulatedPlant& plant() const noexcept { return plant_; }
    // The joint torque the plant gets now (N m): zero for a drive with torque off.
    Vec2 plantTorque() const noexcept;

  private:
    EmulatedPlant plant_;
    std::array<std::unique_ptr<SocketCanBus>, kJoints> buses_;
    std::array<std::unique_ptr<Epos2Emulator>, kJoints> drives_;
};

}  // namespace exo::hal
