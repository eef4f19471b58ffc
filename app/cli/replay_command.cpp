// `replay`: the controller open loop on recorded measurements, so a researcher can
// re-run a recorded session with other gains and compare what the controller would
// have commanded.
#include <iterator>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/run_options.h"
#include "app/cli/weights_file.h"
#include "core/config/controller_factory.h"
#include "core/config/exercise_file.h"
#include "core/io/csv_file.h"
#include "core/io/measurement_csv.h"

namespace exo::cli {
namespace {

struct ReplayOptions {
    RunOptions run;
    std::string in_path;
    std::string out_path;
};

void runReplay(const ReplayOptions& o) {
    RunConfig config;
    if (!o.run.request.config_path.empty()) config = loadRunConfig(o.run.request.config_path);
    const Exercise exercise = o.run.request.exercise == "paper"
                                  ? paperProtocol()
                                  : loadExerciseFile(o.run.request.exercise);
    validateExercise(exercise, config.plant.limits);
    auto controller = makeController(config);
    if (!o.run.weights_in.empty()) controller->loadLearnedState(readBinaryFile(o.run.weights_in));
    const auto rows = readMeasurementCsv(o.in_path, config.period);

    CsvFile out(o.out_path);
    auto it = std::back_inserter(out.buffer());
    const auto label = controller->parameterLabel();
    const auto parameter_count = controller->parameters().size();
    fmt::format_to(it, "t,u_nn_1,u_nn_2,u_sm_1,u_sm_2,s_norm,w_norm");
    for (std::size_t i = 1; i <= parameter_count; ++i) fmt::format_to(it, ",{}_{}", label, i);
    fmt::format_to(it, ",u_1,u_2\n");
    controller->reset();
    for (const auto& row : rows) {
        const ControlOutput c =
            controller->step({row.t, row.q, row.dq, desiredAt(exercise, row.t)});
        fmt::format_to(it, "{},{},{},{},{},{},{}", row.t, c.u_model[0], c.u_model[1], c.u_robust[0],
                       c.u_robust[1], c.s_norm, c.w_norm);
        for (double p : controller->parameters()) fmt::format_to(it, ",{}", p);
        fmt::format_to(it, ",{},{}\n", c.u[0], c.u[1]);
        out.rowDone();
    }
    out.close();
    fmt::print("replayed {} steps from {} into {}\n", rows.size(), o.in_path, o.out_path);
}

}  // namespace

void addReplayCommand(CLI::App& app) {
    auto options = std::make_shared<ReplayOptions>();
    CLI::App* cmd = app.add_subcommand(
        "replay",
        "run the controller open loop on recorded measurements (t, q_1, q_2, dq_1, dq_2)");
    addExerciseOptions(*cmd, options->run.request);
    cmd->add_option("--in", options->in_path, "STATES.csv, one row per 1 ms step")->required();
    cmd->add_option("--out", options->out_path, "OUT.csv for the controller's outputs")->required();
    cmd->add_option("--weights-in", options->run.weights_in,
                    "start from the learned state in FILE");
    cmd->callback([options] { runReplay(*options); });
}

}  // namespace exo::cli
