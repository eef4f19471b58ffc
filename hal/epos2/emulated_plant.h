#pragma once
// The simulated plant as the two emulated drives see it: each drive latches its motor
// current, and the first drive to see a new SYNC advances the (coupled, 2-DOF) plant
// one control period with both currents, then samples the sensors once for both. The
// brakes hold the joints unless both drives have torque enabled. Same timing as
// SimulatedExo: the first SYNC only samples.
#include <array>
#include <cstdint>

#include "core/sim/simulator.h"

namespace exo::hal {

class EmulatedPlant {
  public:
    EmulatedPlant(const PlantParams& plant, const SubjectSpec& subject, double dt,
                  std::uint64_t seed, const Vec2& initial_position);

    void setCurrent(int joint, double amps) noexcept { current_[joint] = amps; }
    void setTorqueEnabled(int joint, bool enabled) noexcept { enabled_[joint] = enabled; }
    // sync_index counts SYNCs from 1 as each drive sees them.
    void onSync(long sync_index) noexcept;

    const Measurement& measured() const noexcept { return measured_; }
    double appliedCurrent(int joint) const noexcept;
    double time() const noexcept { return sim_.time(); }
    double dt() const noexcept { return sim_.dt(); }
    const PlantParams& params() const noexcept { return params_; }
    const Simulator& simulator() const noexcept { return sim_; }

  private:
    PlantParams params_;
    Simulator sim_;
    std::array<double, kJoints> current_{};
    std::array<bool, kJoints> enabled_{};
    long last_sync_ = 0;
    Measurement measured_;
};

}  // namespace exo::hal
