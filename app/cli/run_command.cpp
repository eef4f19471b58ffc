// `run`: a session through the real-time runtime (worker thread, safety supervisor,
// rings), paced by the wall clock with --realtime or free-running.
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/run_options.h"
#include "app/cli/weights_file.h"
#include "core/config/controller_factory.h"
#include "core/runtime/log_setup.h"
#include "services/session/session_json.h"

namespace exo::cli {
namespace {

struct RunCommandOptions {
    RunOptions run;
    bool realtime = false;
};

void runSession(const RunCommandOptions& o) {
    setUpLogging(false);
    const services::ResolvedRun run = services::resolveRun(o.run.request);
    auto controller = makeController(run.config, run.plant);
    loadWeightsFile(*controller, o.run.weights_in);
    const services::SessionOptions session = o.run.session("run", o.realtime);
    services::SessionControl control;
    const services::SessionReport r = services::runSession(run, *controller, session, control);
    if (!o.run.weights_out.empty()) {
        writeBinaryFile(o.run.weights_out, controller->saveLearnedState());
    }
    fmt::print("session {}: {} cycles in {:.3f} s{}; RMS error after 10 s {:.5f} / {:.5f} rad\n",
               db::toString(r.status), r.loop.cycles, r.wall_time_s,
               o.realtime ? " (real time)" : "", r.summary.rms_error_after_settle[0],
               r.summary.rms_error_after_settle[1]);
    if (r.status != db::SessionStatus::Completed)
        fmt::print("  {}: {}\n", db::toString(r.status), r.end_reason);
    if (!o.run.json_path.empty()) {
        services::writeJsonFile(o.run.json_path, r.toJson(run, session, *controller));
    }
}

}  // namespace

void addRunCommand(CLI::App& app) {
    auto options = std::make_shared<RunCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "run", "a session through the real-time runtime: worker thread, safety supervisor");
    addSimulationOptions(*cmd, options->run);
    addPlantOptions(*cmd, options->run.request);
    addRangeOfMotionOptions(*cmd, options->run.request);
    addBackendOptions(*cmd, options->run);
    cmd->add_flag("--realtime", options->realtime,
                  "pace the loop by the wall clock (SCHED_FIFO and mlockall when permitted)");
    cmd->callback([options] { runSession(*options); });
}

}  // namespace exo::cli
