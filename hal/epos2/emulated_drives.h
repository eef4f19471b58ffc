#pragma once
// The `can-emulated` hardware: a virtual CAN network with the simulated plant behind
// two emulated EPOS2 drives, and one free endpoint for the master (CanExo). Faults by
// name go to a drive (all but bus-off) or to the network (bus-off). The EmulatedDevice
// is the bench's truth: wiring, index, switches, brakes, processing time, the posture
// at power-on and the bus's bitrate (frames take their bit time on the wire).
// Time: by default the network runs on its own ManualClock, the time of the emulated
// plant, which moves with the frames on the wire and the waits of the master's
// receive(); and, as a paced loop would sleep until its next period, the master's SYNC
// goes out no sooner than one control period after the one before (the clock jumps to
// that time as the SYNC is sent). A test passes its own ManualClock and moves it
// itself, e.g. to pace or stall the loop. Untimed (bitrate 0): one period per SYNC.
#include <array>
#include <memory>

#include "hal/can/virtual_can_bus.h"
#include "hal/clock/manual_clock.h"
#include "hal/epos2/drive_config.h"
#include "hal/epos2/emulated_device.h"
#include "hal/epos2/emulated_fault.h"
#include "hal/epos2/emulated_plant.h"
#include "hal/epos2/epos2_emulator.h"

namespace exo::hal {

class EmulatedDrives {
  public:
    EmulatedDrives(const PlantParams& plant, const SubjectSpec& subject, double dt,
                   std::uint64_t seed, const EmulatedDevice& device, const DriveConfig& drives,
                   ManualClock* clock = nullptr);
    // The default device, powered on at `power_on_posture`.
    EmulatedDrives(const PlantParams& plant, const SubjectSpec& subject, double dt,
                   std::uint64_t seed, const Vec2& power_on_posture, const DriveConfig& drives,
                   ManualClock* clock = nullptr);
    ~EmulatedDrives();
    EmulatedDrives(const EmulatedDrives&) = delete;
    EmulatedDrives& operator=(const EmulatedDrives&) = delete;

    CanBus& masterBus() noexcept { return *master_; }
    VirtualCanNetwork& network() noexcept { return network_; }
    const ManualClock& clock() const noexcept { return *clock_; }
    Epos2Emulator& drive(int joint) noexcept { return *drives_[joint]; }
    const EmulatedPlant& plant() const noexcept { return plant_; }
    // The bench's patient: the one strapped in from now on (subject "exo": nobody).
    void attachSubject(const SubjectSpec& subject) { plant_.attachSubject(subject); }

    // Now, or at session time `at` (seconds; the drives' SYNC clock). bus-off acts on
    // the network; a scheduled bus-off starts at the first SYNC at or after `at`.
    void inject(EmulatedFault fault, int joint = 0) noexcept;
    void schedule(EmulatedFault fault, double at, int joint = 0);

  private:
    class SyncWatcher;

    ManualClock own_clock_;
    ManualClock* clock_;
    VirtualCanNetwork network_;
    EmulatedPlant plant_;
    VirtualCanEndpoint* master_ = nullptr;
    std::array<std::unique_ptr<Epos2Emulator>, kJoints> drives_;
    std::unique_ptr<SyncWatcher> watcher_;
};

}  // namespace exo::hal
