#pragma once
// An assessment as a session: the protocol watching every stretch for the patient's end-feel.
// The loop's hardware is wrapped so that each reading it takes also reaches the protocol
// (AssessmentProtocol::observe) on the real-time thread, before the loop asks the trajectory
// for its next state; the loop itself is unchanged. The service ends the session once the
// protocol's last piece is over (its plan shrinks when stretches end early).
#include <memory>

#include "core/exercise/assessment_protocol.h"
#include "core/exercise/end_feel_watch.h"
#include "core/hardware/exo_hardware.h"
#include "services/session/run_request.h"

namespace exo::services {

// Forwards everything to `inner`; read() also passes the reading to the protocol.
class ObservedHardware final : public ExoHardware {
  public:
    ObservedHardware(ExoHardware& inner, AssessmentProtocol& protocol)
        : inner_(inner), protocol_(protocol) {}

    void configure() override { inner_.configure(); }
    void activate() override { inner_.activate(); }
    void deactivate() noexcept override { inner_.deactivate(); }
    HardwareState state() const noexcept override { return inner_.state(); }
    const HardwareFault& fault() const noexcept override { return inner_.fault(); }
    HwStatus read(HardwareReading& out) noexcept override;
    HwStatus write(const Vec2& torque) noexcept override { return inner_.write(torque); }
    void enterSafeState(FaultCode code, const char* reason) noexcept override {
        inner_.enterSafeState(code, reason);
    }
    Vec2 torqueLimits() const noexcept override { return inner_.torqueLimits(); }
    void engageBrake() noexcept override { inner_.engageBrake(); }
    double enableTimeLimit() const noexcept override { return inner_.enableTimeLimit(); }
    double brakeEngageDelay() const noexcept override { return inner_.brakeEngageDelay(); }

  private:
    ExoHardware& inner_;
    AssessmentProtocol& protocol_;
};

// What an assessment session adds to the loop: the watch, and the hardware that feeds it.
struct AssessmentWatch {
    AssessmentProtocol* protocol = nullptr;
    std::unique_ptr<EndFeelWatch> watch;
    std::unique_ptr<ObservedHardware> hardware;
};

// `protocol` and `hardware` must outlive the result.
AssessmentWatch watchAssessment(AssessmentProtocol& protocol, ExoHardware& hardware,
                                const ResolvedRun& run);

}  // namespace exo::services
