#include "services/session/assessment_session.h"

namespace exo::services {

HwStatus ObservedHardware::read(HardwareReading& out) noexcept {
    const HwStatus status = inner_.read(out);
    if (status != HwStatus::NotActive) protocol_.observe(out.q, out.dq, out.torque_measured);
    return status;
}

AssessmentWatch watchAssessment(AssessmentProtocol& protocol, ExoHardware& hardware,
                                const ResolvedRun& run) {
    AssessmentWatch w;
    w.protocol = &protocol;
    EndFeelLimits limits;
    limits.end_feel_torque = protocol.options().end_feel_torque;
    limits.drive_limit = hardware.torqueLimits();
    w.watch = std::make_unique<EndFeelWatch>(
        EndFeelWatch::rigidArm(run.plant.params, run.plant.subject), limits, run.config.period);
    protocol.watchEndFeel(w.watch.get());
    w.hardware = std::make_unique<ObservedHardware>(hardware, protocol);
    return w;
}

}  // namespace exo::services
