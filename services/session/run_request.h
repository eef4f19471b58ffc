#pragma once
// What a session runs, as the therapist or the command line chose it, and what that
// choice resolves to once checked: the config, the subject, the exercise, the plant.
// One copy for `simulate`, `run`, `session run` and the GUI.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config/run_config.h"
#include "core/exercise/assessment_protocol.h"
#include "core/exercise/exercise.h"
#include "core/model/plant_choice.h"
#include "core/model/plant_params.h"
#include "services/session/config_file.h"

namespace exo::services {

// A range of motion the therapist allows for one joint, rad.
struct JointRange {
    double min = 0.0;
    double max = 0.0;
};

// The kind of session a passive stretch assessment is (issue 21); every other is an exercise.
inline constexpr const char* kAssessmentKind = "assessment";

struct RunRequest {
    std::string subject = "s2";      // exo, s1, s2, MASS:HEIGHT or FILE.yaml (a simulated subject)
    std::string exercise = "paper";  // paper or FILE.yaml
    std::string config_path;         // empty: the built-in defaults
    std::optional<double> duration;  // default: the exercise's
    std::uint64_t seed = 1;
    std::optional<double> velocity_noise;
    // The controller and the plant (the seed-001 study runs on the payload arm).
    std::optional<std::string> controller;  // default: the config's controller.kind
    std::string plant = "exo";
    std::optional<std::string> trajectory;  // line | exercise
    std::optional<double> payload;
    std::optional<double> drift_from;
    // The subject's range of motion per joint (shoulder, elbow), narrowing the device's; none:
    // the device's range. From --rom-shoulder / --rom-elbow.
    std::array<std::optional<JointRange>, kJoints> range_of_motion{};
    // The approach from the arm's posture to the exercise's start (--approach on|off);
    // none: the config's session.approach (on by default).
    std::optional<bool> approach;
    // Set: the passive stretch assessment instead of the exercise (which is then ignored), run
    // by the controller assessment-pd (the default; no other controller is accepted).
    std::optional<AssessmentOptions> assessment;
};

// What a request resolves to, validated.
struct ResolvedRun {
    ConfigFile config_file;  // the config as read, once (the snapshot records its text)
    RunConfig config;        // config_file.run with the request's choices (noise, controller)
    SubjectSpec subject;
    Exercise exercise;
    double duration = 0.0;
    PlantChoice plant;             // the plant simulated (exo: config.plant + subject)
    bool line_trajectory = false;  // the payload arm's straight line instead of the exercise
    double drift_from = 10.0;      // s: where the parameter drift rate starts
    // The range of motion the session may use: the device's, or the subject's narrower one.
    std::array<JointLimits, kJoints> range_of_motion{};
    std::uint64_t seed = 1;        // of the measurement noise
    std::optional<bool> approach;  // overrides session.approach when set
    // Set: the session is an assessment (kind "assessment"), with these options as given (the
    // protocol clamps the fast velocity: assessmentProtocol(run).options() says what ran).
    // `exercise` is then a hold at the protocol's start lasting its duration, named
    // "assessment", so that everything keyed on the exercise (start posture, snapshot) works.
    std::optional<AssessmentOptions> assessment;

    bool isAssessment() const noexcept { return assessment.has_value(); }
    const char* kind() const noexcept { return isAssessment() ? kAssessmentKind : "exercise"; }
};

// The device's limits narrowed to the ranges the request gives. Throws std::invalid_argument
// naming the option (--rom-shoulder, --rom-elbow) when a range is empty, not finite or
// leaves the device's range.
std::array<JointLimits, kJoints> requestedRangeOfMotion(const RunRequest& request,
                                                        std::array<JointLimits, kJoints> device);

// Throws std::invalid_argument or ConfigError with what is wrong.
ResolvedRun resolveRun(const RunRequest& request);
// The assessment a resolved assessment run runs: its options in the run's range of motion and
// the config's safety velocity limit. Throws std::logic_error when the run is no assessment.
AssessmentProtocol assessmentProtocol(const ResolvedRun& run);
// The part of a request every run shares: the config file (read here, once), the noise,
// the controller, the seed. Throws as resolveRun.
void applyConfigChoices(const RunRequest& request, ResolvedRun& run);

}  // namespace exo::services
