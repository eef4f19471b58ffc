#pragma once
// Runs the passive stretch assessment on a simulated subject the way `assess` does, and fits it.
#include <string>
#include <utility>
#include <vector>

#include "core/config/controller_factory.h"
#include "core/model/subject_impedance.h"
#include "services/impedance/log_collector.h"
#include "services/impedance/run_estimate.h"
#include "services/session/session_service.h"

namespace exo::test {

// The issue's example subject: 80 kg, 1.75 m, a reflex at the elbow.
inline SubjectSpec issueSubject() {
    SubjectSpec s = parseSubject("80:1.75");
    s.label = "issue-example";
    s.impedance[0] = {3.0, 0.4, 0.2, 0.0, 0.0};
    s.impedance[1] = {6.0, 0.6, 1.2, 2.0, 0.8};
    return s;
}

// Every sample whole, for the tests that look at more than the fit reads.
class SampleRecorder final : public services::SessionListener {
  public:
    void onSample(const TelemetrySample& sample) override { samples.push_back(sample); }
    void onEvent(const SessionEvent&) override {}
    std::vector<TelemetrySample> samples;
};

struct AssessmentRun {
    services::ResolvedRun run;
    services::SessionReport report;
    services::MotionLog log;  // what the fit reads
    services::ImpedanceEstimate estimate;
    std::vector<TelemetrySample> samples;  // the whole log

    JointImpedanceTruth truth(int joint) const {
        return impedanceTruth(run.plant.params, run.plant.subject, joint);
    }
};

// Where the emulated arm is when its drives power up before a commissioned CAN session: the
// forearm hanging low. At the rest posture (0, 0.785) the direction check's +-3 N m on the elbow,
// with no gravity compensation, lets the subject's forearm fall faster than the commissioning's
// 1.5 rad/s limit (the emulated plant carries the subject; commissioning assumes no patient).
inline const Vec2 kCanPowerOnPosture{0.0, 0.2};

inline AssessmentRun runAssessment(const SubjectSpec& subject, std::uint64_t seed, double noise,
                                   const std::string& backend = "sim",
                                   const AssessmentOptions& protocol = {}) {
    services::RunRequest request;
    request.subject = "s1";  // replaced below by the simulated subject with its impedance
    request.seed = seed;
    request.velocity_noise = noise;
    request.assessment = protocol;
    AssessmentRun a{services::resolveRun(request), {}, {}, {}, {}};
    a.run.subject = subject;
    a.run.plant.subject = subject;
    auto controller = makeController(a.run.config, a.run.plant);
    services::SessionOptions options;
    options.command = "test";
    options.backend = backend;
    // The CAN drives count from 0 at their power-on: commissioned (homed) first, on the same
    // drives, the arm powered on with its forearm hanging (kCanPowerOnPosture).
    if (backend != "sim") {
        options.home = true;
        options.power_on_posture = kCanPowerOnPosture;
    }
    services::SessionControl control;
    SampleRecorder recorder;
    a.report = services::runSession(a.run, *controller, options, control, &recorder);
    a.samples = std::move(recorder.samples);
    a.log = services::motionLog(a.samples);
    a.estimate = services::estimateRun(a.run, a.log, a.report.segments);
    return a;
}

}  // namespace exo::test
