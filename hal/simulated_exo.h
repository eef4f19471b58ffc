#pragma once
// The plant simulator behind the ExoHardware interface. Each read() first advances the
// plant over the previous control period with the torque of the last write() (zero and
// brakes engaged outside Active), then samples the sensors: the same timing as a
// SYNC-driven drive cycle. Its clock is the plant's: reading and fault times are
// simulated seconds since configure(). It follows ExoHardware's contract (a fault kept
// until configure(), nothing sampled before it).
#include <cstdint>

#include "core/hardware/exo_hardware.h"
#include "core/model/plant_choice.h"
#include "core/sim/simulator.h"

namespace exo::hal {

class SimulatedExo final : public ExoHardware {
  public:
    SimulatedExo(const PlantParams& plant, const SubjectSpec& subject, double dt,
                 std::uint64_t seed, const Vec2& initial_position);
    // Any plant the simulator knows (the exoskeleton + subject, the payload arm).
    SimulatedExo(const PlantChoice& plant, double dt, std::uint64_t seed,
                 const Vec2& initial_position);

    void configure() override;
    void activate() override;
    void deactivate() noexcept override;
    HardwareState state() const noexcept override { return state_; }
    const HardwareFault& fault() const noexcept override { return fault_; }

    HwStatus read(HardwareReading& out) noexcept override;
    HwStatus write(const Vec2& torque) noexcept override;
    void enterSafeState(FaultCode code, const char* reason) noexcept override;
    Vec2 torqueLimits() const noexcept override { return sim_.torqueLimits(); }

    // For tests and diagnostics: the plant's true state.
    const Simulator& simulator() const noexcept { return sim_; }

  private:
    Simulator sim_;
    Vec2 initial_position_;
    HardwareState state_ = HardwareState::Unconfigured;
    HardwareFault fault_;
    Vec2 held_torque_ = Vec2::Zero();
    Vec2 applied_torque_ = Vec2::Zero();
    bool sampled_once_ = false;
};

}  // namespace exo::hal
