// `simulate`: an exercise (or seed 001's line) on the simulated plant, free-running, as
// fast as the machine allows, through the same supervised session as every other run.
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/cli/commands.h"
#include "app/cli/run_options.h"
#include "app/cli/weights_file.h"
#include "core/config/controller_factory.h"
#include "services/session/session_json.h"

namespace exo::cli {
namespace {

std::string plantLabel(const services::ResolvedRun& run) {
    if (run.plant.kind == PlantKind::PayloadArm) {
        return fmt::format("payload-arm ({} kg)", run.plant.payload_arm.payload);
    }
    return "subject " + run.subject.label;
}

void printDrift(const services::ResolvedRun& run, const services::SessionReport& r) {
    if (r.final_parameters.empty()) return;
    fmt::print("  parameters at the end: {:.5g}\n", fmt::join(r.final_parameters, ", "));
    if (r.parameter_drift.empty()) return;
    fmt::print("  parameter drift from {} s: {:.5g} per s\n", run.drift_from,
               fmt::join(r.parameter_drift, ", "));
}

void printSummary(const std::string& subject, const services::SessionReport& r) {
    const auto& s = r.summary;
    fmt::print("{}: {} ({} steps of the exercise, {} cycles in {:.3f} s, {:.0f}x real time)\n",
               subject, db::toString(r.status), s.steps, r.loop.cycles, r.wall_time_s,
               s.duration / r.wall_time_s);
    fmt::print("  RMS error after 10 s: shoulder {:.5f} rad, elbow {:.5f} rad\n",
               s.rms_error_after_settle[0], s.rms_error_after_settle[1]);
    fmt::print("  max |e|: shoulder {:.5f} rad, elbow {:.5f} rad\n", s.max_abs_error[0],
               s.max_abs_error[1]);
    const double last = s.last_time_s_at_or_above_delta;
    fmt::print(
        "  peak |u|: {:.2f} / {:.2f} N m (limits {:.1f} / {:.1f}); peak ||s|| {:.3f}; "
        "last ||s|| >= delta: {}\n",
        s.peak_abs_u[0], s.peak_abs_u[1], r.torque_limits[0], r.torque_limits[1], s.peak_s_norm,
        last < 0.0 ? std::string("never") : fmt::format("{:.3f} s", last));
    if (r.status != db::SessionStatus::Completed)
        fmt::print("  {}: {}\n", db::toString(r.status), r.end_reason);
}

void runSimulate(const RunOptions& o) {
    const services::ResolvedRun run = services::resolveRun(o.request);
    auto controller = makeController(run.config, run.plant);
    loadWeightsFile(*controller, o.weights_in);
    services::SessionOptions session = o.session("simulate", false);
    session.csv_exercise_only = true;  // one row per step of the exercise: `replay` reads it
    services::SessionControl control;
    const services::SessionReport r = services::runSession(run, *controller, session, control);
    if (!o.weights_out.empty()) writeBinaryFile(o.weights_out, controller->saveLearnedState());
    printSummary(plantLabel(run), r);
    printDrift(run, r);
    if (!o.json_path.empty()) {
        nlohmann::json j = r.toJson(run, session, *controller);
        j["weights_in"] = o.weights_in;
        services::writeJsonFile(o.json_path, j);
    }
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    CLI::App* cmd = app.add_subcommand(
        "simulate",
        "run an exercise on the simulated exoskeleton, headless, faster than real time, "
        "through the supervised session loop");
    addSimulationOptions(*cmd, *options);
    addPlantOptions(*cmd, options->request);
    addRangeOfMotionOptions(*cmd, options->request);
    addBackendOptions(*cmd, *options);
    cmd->callback([options] { runSimulate(*options); });
}

}  // namespace exo::cli
