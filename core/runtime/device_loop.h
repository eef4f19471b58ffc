#pragma once
// A supervised cycle for what commissioning does with the drives and no patient attached (the
// direction check, the drives' own homing): the session's pacer, its latched emergency stop
// read first in every cycle, the hardware's own supervision, and limits of its own (the joints'
// speed, how far they travel from where they were, a timeout). It ends the way a session does:
// the brakes engaged first, the current off after their delay; a fault or the emergency stop
// takes it off at once. The one loop besides SessionLoop that drives hardware, and only on the
// commissioning path. run() is real-time safe: noexcept, no allocation, no logging.
#include <array>
#include <cstdint>

#include "core/hardware/exo_hardware.h"
#include "core/runtime/command_mailbox.h"
#include "core/runtime/session_types.h"

namespace exo {

struct DeviceLimits {
    double velocity = 1.5;  // rad/s, any joint
    double travel = 0.35;   // rad from the posture at the first cycle, any joint
    double timeout = 60.0;  // s for the whole procedure
};

// What a commissioning step does, cycle by cycle. step() runs on the loop's thread: noexcept,
// no allocation.
class DeviceProcedure {
  public:
    virtual ~DeviceProcedure() = default;
    // The torque to write this cycle (a drive in homing mode moves by itself and ignores it);
    // false once the procedure is done.
    virtual bool step(const HardwareReading& reading, double t, Vec2& torque) noexcept = 0;
    // Why it failed when step() said done without succeeding (nullptr: it succeeded).
    virtual const char* failure() const noexcept { return nullptr; }
};

struct DeviceRunResult {
    bool ok = false;
    SessionEvent event;     // the failure, or "done"
    double duration = 0.0;  // s of the procedure's clock
    std::uint64_t cycles = 0;
};

class DeviceLoop {
  public:
    DeviceLoop(ExoHardware& hardware, CommandMailbox& commands, double period, bool realtime,
               const DeviceLimits& limits) noexcept;

    // The hardware must be Active (activate() done). Cycles until the procedure is done or a
    // limit, a fault or the emergency stop ends it; the hardware is then in Configured (done)
    // or Error.
    DeviceRunResult run(DeviceProcedure& procedure) noexcept;

  private:
    bool supervise(const HardwareReading& reading, HwStatus status, double t,
                   DeviceRunResult& result) noexcept;
    void fail(DeviceRunResult& result, const SessionEvent& event, FaultCode code) noexcept;
    // The controlled end: the brakes engaged, then the current off.
    void finish(Vec2 torque, double t, DeviceRunResult& result) noexcept;

    ExoHardware& hardware_;
    CommandMailbox& commands_;
    double period_;
    bool realtime_;
    DeviceLimits limits_;
    Vec2 start_ = Vec2::Zero();
};

}  // namespace exo
