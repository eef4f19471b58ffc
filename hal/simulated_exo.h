#pragma once
// The plant simulator behind the ExoHardware interface. Each read() first advances the
// plant over the previous control period with the torque of the last write() (zero and
// brakes engaged outside Active), then samples the sensors: the same timing as a
// SYNC-driven drive cycle. Its clock is the plant's: reading and fault times are
// simulated seconds since configure(). It follows ExoHardware's contract (a fault kept
// until configure(), nothing sampled before it). The brakes act at once unless given
// delays (setBrakeDelays): then they release and engage that long after the command, and
// the safe state lets the arm fall for the engage delay, as a real brake does.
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
    void engageBrake() noexcept override;
    double enableTimeLimit() const noexcept override { return brake_release_delay_; }
    double brakeEngageDelay() const noexcept override { return brake_engage_delay_; }

    // The brakes' delays on the plant's clock, s (default 0: they act at once, as the
    // simulator has always had them). Before configure().
    void setBrakeDelays(double release_s, double engage_s) noexcept {
        brake_release_delay_ = release_s;
        brake_engage_delay_ = engage_s;
    }

    // For tests and diagnostics: the plant's true state.
    const Simulator& simulator() const noexcept { return sim_; }

  private:
    Simulator sim_;
    Vec2 initial_position_;
    HardwareState state_ = HardwareState::Unconfigured;
    HardwareFault fault_;
    void commandBrake(bool engage) noexcept;
    void updateBrake() noexcept;

    Vec2 held_torque_ = Vec2::Zero();
    Vec2 applied_torque_ = Vec2::Zero();
    bool sampled_once_ = false;
    double brake_release_delay_ = 0.0;
    double brake_engage_delay_ = 0.0;
    BrakeState brake_ = BrakeState::Engaged;
    double brake_due_ = 0.0;  // plant time when a Releasing/Engaging brake gets there
};

}  // namespace exo::hal
