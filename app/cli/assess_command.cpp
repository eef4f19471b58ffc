// `assess`: the passive stretch assessment on a simulated subject (not recorded), then the
// impedance fitted from its log, beside the truth the subject was simulated with.
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/impedance_print.h"
#include "app/cli/run_options.h"
#include "core/config/controller_factory.h"
#include "core/model/subject_impedance.h"
#include "core/runtime/log_setup.h"
#include "services/impedance/impedance_record.h"
#include "services/impedance/log_collector.h"
#include "services/impedance/run_estimate.h"
#include "services/session/session_json.h"
#include "services/session/session_service.h"

namespace exo::cli {
namespace {

struct AssessOptions {
    services::RunRequest request;
    AssessmentOptions protocol;
    std::string backend = "sim";
    std::string json_path;
    std::string csv_path;
    RunOptions::Commissioning commissioning;
};

nlohmann::json truthJson(const services::ResolvedRun& run) {
    nlohmann::json out;
    for (int j = 0; j < kJoints; ++j) {
        const JointImpedanceTruth t = impedanceTruth(run.plant.params, run.plant.subject, j);
        out[kJointNames[j]] = {{"stiffness", t.stiffness},
                               {"damping", t.damping},
                               {"rest_angle", t.rest_angle},
                               {"reflex_gain", t.reflex_gain},
                               {"reflex_threshold", t.reflex_threshold}};
    }
    return out;
}

// The fit as every command prints it (impedance_print.h), then per joint the truth the
// subject was simulated with.
void printEstimate(const services::ResolvedRun& run, const services::ImpedanceEstimate& e) {
    printImpedance(services::storedImpedance(0, e));
    fmt::print("truth (the simulated subject):\n");
    for (int j = 0; j < kJoints; ++j) {
        const JointImpedanceTruth t = impedanceTruth(run.plant.params, run.plant.subject, j);
        fmt::print(
            "  {}: stiffness {:.3f} N m/rad, damping {:.3f} N m s/rad, rest angle {:.3f} rad, "
            "reflex gain {:.3f} N m s/rad, threshold {:.3f} rad/s{}\n",
            kJointNames[j], t.stiffness, t.damping, t.rest_angle, t.reflex_gain, t.reflex_threshold,
            e.joints[j].fitted && !e.joints[j].threshold_identified
                ? " (the fit's threshold is not identified: no reflex)"
                : "");
    }
}

void runAssess(AssessOptions o) {
    setUpLogging(false);
    if (o.backend != "sim" && o.backend != "can-emulated") {
        throw std::invalid_argument(fmt::format(
            "--backend {}: `assess` runs on a simulated subject: sim or can-emulated (a real "
            "patient's assessment is `session assess`, recorded)",
            o.backend));
    }
    o.request.assessment = o.protocol;
    const services::ResolvedRun run = services::resolveRun(o.request);
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions session;
    session.command = "assess";
    session.backend = o.backend;
    session.csv_path = o.csv_path;
    o.commissioning.applyTo(session);
    services::SessionControl control;
    services::LogCollector log;
    const services::SessionReport r =
        services::runSession(run, *controller, session, control, &log);
    if (r.aborted()) throw std::runtime_error("the assessment did not complete: " + r.end_reason);
    const AssessmentProtocol protocol = services::assessmentProtocol(run);
    fmt::print(
        "assessment of {} on {}: {:.1f} s ({} repeats, slow {:.3f} rad/s, fast {:.3f} "
        "rad/s), {}\n",
        run.subject.label, o.backend, r.planned, protocol.options().repeats,
        protocol.options().slow_velocity, protocol.options().fast_velocity, r.end_reason);
    const services::ImpedanceEstimate estimate = services::estimateRun(run, log.log(), r.segments);
    printEstimate(run, estimate);
    if (!o.json_path.empty()) {
        nlohmann::json j = services::impedanceJson(estimate);
        j["truth"] = truthJson(run);
        j["subject"] = run.subject.label;
        j["backend"] = o.backend;
        j["seed"] = run.seed;
        j["velocity_noise"] = run.config.plant.sensor.velocity_noise_sigma;
        j["protocol"] = {{"duration", r.planned},  // as it ran: stretches end at end-feel
                         {"slow_velocity", protocol.options().slow_velocity},
                         {"fast_velocity", protocol.options().fast_velocity},
                         {"hold_s", protocol.options().hold_s},
                         {"repeats", protocol.options().repeats},
                         {"margin", protocol.options().margin}};
        j["session"] = {{"final_state", db::toString(r.status)},
                        {"end_reason", r.end_reason},
                        {"cycles", r.loop.cycles}};
        services::writeJsonFile(o.json_path, j);
    }
}

}  // namespace

void addAssessCommand(CLI::App& app) {
    auto o = std::make_shared<AssessOptions>();
    CLI::App* cmd = app.add_subcommand(
        "assess",
        "the passive stretch assessment on a simulated subject (not recorded): the joints' "
        "stiffness, damping and reflex fitted, with 95 % intervals, beside the truth");
    cmd->add_option("--subject", o->request.subject,
                    "s1, s2, MASS:HEIGHT or a subject file FILE.yaml (body, passive, reflex)")
        ->capture_default_str();
    cmd->add_option("--backend", o->backend,
                    "sim, or can-emulated (the torque from the drives' measured current)")
        ->capture_default_str();
    addCommissioningOptions(*cmd, o->commissioning);
    cmd->add_option("--velocity-noise", o->request.velocity_noise,
                    "rad/s, Gaussian noise on the measured velocity");
    cmd->add_option("--seed", o->request.seed, "of the measurement noise")->capture_default_str();
    cmd->add_option("--config", o->request.config_path,
                    "a config file (controller.assessment-pd, plant, safety)");
    cmd->add_option("--repeats", o->protocol.repeats, "of the slow and fast stretches")
        ->capture_default_str();
    cmd->add_option("--slow-velocity", o->protocol.slow_velocity, "rad/s")->capture_default_str();
    cmd->add_option("--fast-velocity", o->protocol.fast_velocity,
                    "rad/s (clamped below the velocity limit)")
        ->capture_default_str();
    cmd->add_option("--hold", o->protocol.hold_s, "s held at the end of each stretch")
        ->capture_default_str();
    addRangeOfMotionOptions(*cmd, o->request);  // the subject's range the stretches go through
    cmd->add_option("--json", o->json_path, "the figures with their intervals, and the truth");
    cmd->add_option("--csv", o->csv_path, "the 1 kHz log, as `simulate --csv`");
    cmd->callback([o] { runAssess(*o); });
}

}  // namespace exo::cli
