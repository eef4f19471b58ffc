#pragma once
// The master's side of the CiA 402 state machine: given the decoded statusword (never
// what was commanded) it picks the controlword that moves the drive one transition
// towards the target, and flags a timeout when the drive stays in a state that is not
// the target for longer than the transition timeout. Fault reset is a rising edge of
// controlword bit 7; it is tried only for targets that need power. Real-time safe.
#include <cstdint>

#include "hal/cia402/cia402_state.h"

namespace exo::hal::cia402 {

enum class Target : std::uint8_t {
    SwitchOnDisabled,  // no power (disable voltage)
    ReadyToSwitchOn,   // "shutdown": amplifier off, ready
    SwitchedOn,        // amplifier ready, no torque
    OperationEnabled,  // torque applied
    QuickStop,         // quick stop, then no power
};

class Driver {
  public:
    explicit Driver(double transition_timeout_s = 0.5) : timeout_s_(transition_timeout_s) {}

    void setTarget(Target target, double now) noexcept;
    // Feeds the latest statusword; returns the controlword to send now.
    std::uint16_t update(std::uint16_t statusword, double now) noexcept;

    Target target() const noexcept { return target_; }
    State state() const noexcept { return state_; }
    bool reached() const noexcept { return reached_; }
    bool timedOut() const noexcept { return timed_out_; }
    // Where the drive was stuck when the timeout fired.
    State stuckIn() const noexcept { return stuck_in_; }
    double transitionTimeout() const noexcept { return timeout_s_; }

  private:
    std::uint16_t commandFor(State s) noexcept;
    bool isTarget(State s) const noexcept;

    double timeout_s_;
    Target target_ = Target::SwitchOnDisabled;
    State state_ = State::NotReadyToSwitchOn;
    bool have_state_ = false;
    double since_ = 0.0;  // time of the last state change or target change
    bool reached_ = false;
    bool timed_out_ = false;
    State stuck_in_ = State::NotReadyToSwitchOn;
    std::uint16_t last_command_ = kDisableVoltage;
};

}  // namespace exo::hal::cia402
