#pragma once
// A recording wrapper around SimulatedExo for runtime tests: counts writes, remembers
// the cycle of the safe state, and can fail read() from a given cycle on.
#include <vector>

#include "core/control/nn_itsm_controller.h"
#include "core/runtime/session_loop.h"
#include "hal/simulated_exo.h"

namespace exo::test {

class RecordingExo final : public ExoHardware {
  public:
    explicit RecordingExo(const PlantParams& plant = PlantParams{}, const char* subject = "s2")
        : sim_(plant, parseSubject(subject), 0.001, 1, startPosition(paperProtocol())) {}

    void configure() override { sim_.configure(); }
    void activate() override {
        ++activations;
        sim_.activate();
    }
    void deactivate() noexcept override { sim_.deactivate(); }
    HardwareState state() const noexcept override { return sim_.state(); }
    const HardwareFault& fault() const noexcept override { return sim_.fault(); }
    HwStatus read(HardwareReading& out) noexcept override {
        ++reads;
        const HwStatus s = sim_.read(out);
        if (fail_from_read >= 0 && reads >= fail_from_read &&
            sim_.state() == HardwareState::Active) {
            sim_.enterSafeState(FaultCode::DriveFault, "drive 2 reports a fault (test)");
            return HwStatus::Fault;
        }
        return s;
    }
    HwStatus write(const Vec2& torque) noexcept override {
        ++writes;
        last_torque = torque;
        return sim_.write(torque);
    }
    void enterSafeState(FaultCode code, const char* reason) noexcept override {
        safe_state_at_read = reads;
        safe_code = code;
        last_torque.setZero();  // what the plant gets from now on
        sim_.enterSafeState(code, reason);
    }
    Vec2 torqueLimits() const noexcept override { return sim_.torqueLimits(); }
    void engageBrake() noexcept override { sim_.engageBrake(); }
    double enableTimeLimit() const noexcept override { return sim_.enableTimeLimit(); }
    double brakeEngageDelay() const noexcept override { return sim_.brakeEngageDelay(); }
    void setBrakeDelays(double release_s, double engage_s) noexcept {
        sim_.setBrakeDelays(release_s, engage_s);
    }
    const Simulator& simulator() const { return sim_.simulator(); }

    long reads = 0;
    long writes = 0;
    long activations = 0;
    Vec2 last_torque = Vec2::Zero();  // the torque the plant holds now
    long fail_from_read = -1;
    long safe_state_at_read = -1;
    FaultCode safe_code = FaultCode::None;

  private:
    hal::SimulatedExo sim_;
};

// The step start of seed 000 (no approach), as these tests were written for it; the
// approach's tests turn it on.
inline SessionParams defaultSessionParams() {
    SessionParams p;
    p.safety.range_of_motion = PlantParams{}.limits;
    p.approach.enabled = false;
    return p;
}

// A loaded test machine stalls: timing faults out of the way of a test about something else.
inline void tolerateStalls(SessionParams& p) {
    p.safety.stall_warning = 1.0;
    p.safety.max_control_gap = 10.0;
    p.safety.max_missed_share = 0.99;
}

// Everything a session test needs, wired together.
struct SessionRig {
    explicit SessionRig(const SessionParams& p = defaultSessionParams(), double duration = 12.0,
                        const InjectionPlan& plan = {}, const PlantParams& plant = PlantParams{})
        : hw(plant),
          controller(NnItsmParams{}),
          telemetry(p.telemetry_capacity),
          events(p.event_capacity),
          loop(hw, controller, paperProtocol(), duration, p, telemetry, events, commands, nullptr,
               plan) {}

    std::vector<TelemetrySample> drainTelemetry() {
        std::vector<TelemetrySample> all;
        TelemetrySample s;
        while (telemetry.pop(s)) all.push_back(s);
        return all;
    }
    std::vector<SessionEvent> drainEvents() {
        std::vector<SessionEvent> all;
        SessionEvent e;
        while (events.pop(e)) all.push_back(e);
        return all;
    }

    RecordingExo hw;
    NnItsmController controller;
    TelemetryRing telemetry;
    EventRing events;
    CommandMailbox commands;
    SessionLoop loop;
};

}  // namespace exo::test
