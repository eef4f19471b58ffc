#pragma once
// The bench log of the emulated drives (`drive-emulator --log`): one line per event, times
// in seconds on CLOCK_MONOTONIC (the clock of SocketCAN's receive timestamps, the same in
// every process of the machine, so a test can compare it with its own capture):
//   t=12.345678 node=1 state="Operation enabled" from="Switched on"
//   t=12.345678 node=1 master-heartbeat
//   t=12.345678 torque shoulder=1.2345 elbow=-0.5000
// The torque is the joint torque the plant gets (N m): logged at once when a joint's
// torque starts or stops, otherwise at most every `torque_interval` seconds while it
// changes. Lines are flushed as written: the log survives the process being killed.
#include <array>
#include <cstdio>

#include "core/math/types.h"
#include "hal/epos2/epos2_emulator.h"

namespace exo::hal {

class EmulatorLog final : public Epos2Observer {
  public:
    explicit EmulatorLog(std::FILE* out, double torque_interval = 0.01);

    void onStateChanged(int node, cia402::State from, cia402::State to,
                        double time) noexcept override;
    void onMasterHeartbeat(int node, double time) noexcept override;
    void noteTorque(const Vec2& torque, double time) noexcept;
    [[gnu::format(printf, 2, 3)]] void comment(const char* format, ...) noexcept;

  private:
    std::FILE* out_;
    double torque_interval_;
    bool logged_torque_ = false;
    Vec2 last_torque_ = Vec2::Zero();
    double last_torque_time_ = 0.0;
};

}  // namespace exo::hal
