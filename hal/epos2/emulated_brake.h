#pragma once
// A spring-applied holding brake released by its coil: it frees the joint the release
// delay after the coil is energised and holds it again the engage delay after the coil
// is switched off. A switch back before the delay ran out leaves the brake as it was.
namespace exo::hal {

class EmulatedBrake {
  public:
    EmulatedBrake(double release_delay, double engage_delay) noexcept
        : release_delay_(release_delay), engage_delay_(engage_delay) {}

    // The coil at `time` (s); holding while off since the start.
    void setCoil(bool energised, double time) noexcept {
        if (energised == energised_) return;
        held_at_switch_ = engaged(time);
        energised_ = energised;
        switched_at_ = time;
    }
    bool engaged(double time) const noexcept {
        if (energised_) return held_at_switch_ && time < switched_at_ + release_delay_ - 1e-12;
        return held_at_switch_ || time >= switched_at_ + engage_delay_ - 1e-12;
    }
    bool coil() const noexcept { return energised_; }

  private:
    double release_delay_;
    double engage_delay_;
    bool energised_ = false;
    bool held_at_switch_ = true;
    double switched_at_ = 0.0;
};

}  // namespace exo::hal
