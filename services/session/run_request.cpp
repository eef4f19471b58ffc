#include "services/session/run_request.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/config/exercise_file.h"
#include "core/config/subject_file.h"
#include "core/control/assessment_pd_controller.h"

namespace exo::services {
namespace {

void resolvePlant(const RunRequest& o, ResolvedRun& run) {
    run.plant.kind = parsePlantKind(o.plant);
    run.plant.params = run.config.plant;
    run.plant.subject = run.subject;
    const bool arm = run.plant.kind == PlantKind::PayloadArm;
    if (o.payload) {
        if (!arm) throw std::invalid_argument("--payload is for --plant payload-arm");
        run.plant.payload_arm.payload = *o.payload;
    }
    run.plant.payload_arm.validate();
    const std::string trajectory = o.trajectory ? *o.trajectory : (arm ? "line" : "exercise");
    if (trajectory != "line" && trajectory != "exercise") {
        throw std::invalid_argument(
            fmt::format("unknown trajectory '{}': expected line or exercise", trajectory));
    }
    if (trajectory == "line" && !arm) {
        throw std::invalid_argument(
            "--trajectory line is the payload arm's (seed 001): add --plant payload-arm");
    }
    run.line_trajectory = trajectory == "line";
    if (run.line_trajectory && !o.duration) run.duration = 6.0;  // the paper's study
    run.drift_from = o.drift_from ? *o.drift_from : (run.line_trajectory ? 1.5 : 10.0);
    if (arm) {
        // The seed-001 arm is a simulated study robot, not the exoskeleton: its joints turn
        // freely, so the range of motion is a full turn each way.
        for (auto& l : run.range_of_motion) {
            l.position_min = -2.0 * std::numbers::pi;
            l.position_max = 2.0 * std::numbers::pi;
        }
    }
}

bool narrowsAnyJoint(const RunRequest& o) {
    for (const auto& r : o.range_of_motion) {
        if (r) return true;
    }
    return false;
}

// The exercise an assessment stands in for: a hold at the protocol's start for its duration.
Exercise assessmentExercise(const AssessmentProtocol& protocol) {
    Exercise e;
    e.name = kAssessmentKind;
    e.duration = protocol.duration();
    for (int j = 0; j < kJoints; ++j) e.joints[j].A = protocol.start()[j];
    e.start_position = protocol.start();
    return e;
}

void resolveAssessment(const RunRequest& o, ResolvedRun& run) {
    if (o.plant != "exo") {
        throw std::invalid_argument(
            "the assessment measures a subject on the exoskeleton: "
            "--plant exo, not " +
            o.plant);
    }
    if (o.controller && *o.controller != AssessmentPdController::kKind) {
        throw std::invalid_argument(fmt::format(
            "the assessment runs with its fixed-gain controller {} (got --controller {}): an "
            "adapting controller would take up the arm's torque that the assessment measures",
            AssessmentPdController::kKind, *o.controller));
    }
    run.config.controller_kind = std::string(AssessmentPdController::kKind);
    run.assessment = *o.assessment;
    run.assessment->end_feel_torque = run.config.end_feel_torque;  // assessment.end_feel_torque
    const AssessmentProtocol protocol = assessmentProtocol(run);   // throws when it does not fit
    run.exercise = assessmentExercise(protocol);
}

}  // namespace

AssessmentProtocol assessmentProtocol(const ResolvedRun& run) {
    if (!run.assessment) throw std::logic_error("assessmentProtocol: the run is no assessment");
    return AssessmentProtocol(*run.assessment, run.range_of_motion,
                              run.config_file.session.safety.velocity_limit);
}

std::array<JointLimits, kJoints> requestedRangeOfMotion(const RunRequest& o,
                                                        std::array<JointLimits, kJoints> l) {
    for (int j = 0; j < kJoints; ++j) {
        if (!o.range_of_motion[j]) continue;
        const JointRange& r = *o.range_of_motion[j];
        const std::string option = fmt::format("--rom-{}", kJointNames[j]);
        if (!std::isfinite(r.min) || !std::isfinite(r.max) || !(r.min < r.max)) {
            throw std::invalid_argument(fmt::format(
                "{} {} {}: MIN must be a number below MAX (rad, as `subject add` takes them)",
                option, r.min, r.max));
        }
        if (r.min < l[j].position_min || r.max > l[j].position_max) {
            throw std::invalid_argument(fmt::format(
                "{} {} {}: the range must lie inside the device's range for the {} "
                "[{}, {}] rad",
                option, r.min, r.max, kJointNames[j], l[j].position_min, l[j].position_max));
        }
        l[j].position_min = r.min;
        l[j].position_max = r.max;
    }
    return l;
}

void applyConfigChoices(const RunRequest& o, ResolvedRun& run) {
    run.seed = o.seed;
    run.approach = o.approach;
    run.config_file = readConfigFile(o.config_path);
    run.config = run.config_file.run;
    if (o.velocity_noise) run.config.plant.sensor.velocity_noise_sigma = *o.velocity_noise;
    run.config.plant.validate();
    if (o.controller) {
        requireKnownControllerKind(*o.controller);
        run.config.controller_kind = *o.controller;
    }
}

ResolvedRun resolveRun(const RunRequest& o) {
    ResolvedRun run;
    applyConfigChoices(o, run);
    run.subject = parseSubjectOrFile(o.subject);
    run.range_of_motion = run.config.plant.limits;
    if (o.assessment) {
        run.range_of_motion = requestedRangeOfMotion(o, run.range_of_motion);
        resolveAssessment(o, run);
        run.duration = run.exercise.duration;
        resolvePlant(o, run);
        return run;
    }
    run.exercise = o.exercise == "paper" ? paperProtocol() : loadExerciseFile(o.exercise);
    const bool arm = o.plant == "payload-arm";
    if (arm && narrowsAnyJoint(o)) {
        throw std::invalid_argument(
            "--rom-shoulder and --rom-elbow are a subject's range on the exoskeleton (--plant "
            "exo), not for --plant payload-arm");
    }
    if (!arm) {
        run.range_of_motion = requestedRangeOfMotion(o, run.range_of_motion);
        try {
            validateExercise(run.exercise, run.range_of_motion);  // the exo's or the subject's
        } catch (const std::invalid_argument& e) {
            if (!narrowsAnyJoint(o)) throw;
            throw std::invalid_argument(fmt::format(
                "the exercise does not fit the range of motion given by --rom-shoulder / "
                "--rom-elbow: {}",
                e.what()));
        }
    }
    run.duration = o.duration ? *o.duration : run.exercise.duration;
    resolvePlant(o, run);
    return run;
}

}  // namespace exo::services
