#include "hal/epos2/emulated_plant.h"

#include <algorithm>

namespace exo::hal {

EmulatedPlant::EmulatedPlant(const PlantParams& plant, const SubjectSpec& subject, double dt,
                             std::uint64_t seed, const Vec2& initial_position)
    : params_(plant), sim_(plant, subject, dt, seed) {
    sim_.reset(initial_position, Vec2::Zero());
    sim_.setBrake(true);
}

double EmulatedPlant::appliedCurrent(int joint) const noexcept {
    if (!enabled_[joint]) return 0.0;
    const double limit = params_.actuators[joint].current_limit;
    return std::clamp(current_[joint], -limit, limit);
}

void EmulatedPlant::onSync(long sync_index) noexcept {
    if (sync_index <= last_sync_) return;  // the other drive already advanced this period
    const bool first = last_sync_ == 0;
    last_sync_ = sync_index;
    if (!first) {
        // The brakes hold unless both drives apply torque (one brake circuit).
        sim_.setBrake(!(enabled_[0] && enabled_[1]));
        Vec2 torque;
        for (int j = 0; j < kJoints; ++j) {
            torque[j] = appliedCurrent(j) * params_.actuators[j].torquePerAmp();
        }
        sim_.step(torque);
    }
    measured_ = sim_.measure();
}

}  // namespace exo::hal
