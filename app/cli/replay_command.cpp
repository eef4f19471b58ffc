// `replay`: the controller open loop on recorded measurements, so a researcher can
// re-run a recorded session with other gains and compare what the controller would
// have commanded.
#include <cmath>
#include <iterator>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/run_options.h"
#include "app/cli/weights_file.h"
#include "core/config/controller_factory.h"
#include "core/config/exercise_file.h"
#include "core/exercise/quintic_move.h"
#include "core/io/csv_file.h"
#include "core/io/measurement_csv.h"
#include "core/runtime/session_trajectory.h"
#include "services/session/config_file.h"

namespace exo::cli {
namespace {

struct ReplayOptions {
    RunOptions run;
    std::string in_path;
    std::string out_path;
};

// The desired states the session followed, row by row: with the approach (the session's
// own trajectory code, from the first recorded posture), or the exercise alone.
class ReplayTrajectory {
  public:
    ReplayTrajectory(const Exercise& exercise, const services::ConfigFile& file,
                     const ReplayOptions& o, const std::vector<MeasuredRow>& rows)
        : exercise_(exercise), source_(exercise) {
        const RunConfig& config = file.run;
        const SessionParams& params = file.session;
        const bool approach = o.run.request.approach.value_or(params.approach.enabled);
        if (!approach || rows.empty()) return;
        // The loop anchors its approach on the first cycle's reading, for as long as the
        // record says it lasted (t starts at -T): the same move, from the same numbers.
        const double t0 = rows.front().t;
        const double periods = -t0 / config.period;
        if (t0 >= 0.0 || std::fabs(periods - std::round(periods)) > 1e-6) {
            throw std::runtime_error(fmt::format(
                "{}: the first row is at t = {} s; a session with the approach starts at a "
                "negative whole number of periods ({} s), before the exercise's t = 0. {}",
                o.in_path, t0, config.period,
                t0 >= 0.0 ? "It was recorded without the approach: replay it with --approach off"
                          : "Is the file cut?"));
        }
        session_.emplace(source_, exercise.duration, params.pause_ramp_time, params.return_speed);
        const QuinticMove move(rows.front().q, session_->exerciseStart(),
                               std::round(periods) * config.period);
        session_->beginWithApproach(move);
    }
    DesiredState next(double t, double period) {
        return session_ ? session_->next(period) : desiredAt(exercise_, t);
    }

  private:
    const Exercise& exercise_;
    ExerciseTrajectory source_;
    std::optional<SessionTrajectory> session_;
};

void runReplay(const ReplayOptions& o) {
    const services::ConfigFile file = services::readConfigFile(o.run.request.config_path);
    const RunConfig& config = file.run;
    const Exercise exercise = o.run.request.exercise == "paper"
                                  ? paperProtocol()
                                  : loadExerciseFile(o.run.request.exercise);
    validateExercise(exercise, config.plant.limits);
    auto controller = makeController(config);
    if (!o.run.weights_in.empty()) controller->loadLearnedState(readBinaryFile(o.run.weights_in));
    const auto rows = readMeasurementCsv(o.in_path, config.period);
    ReplayTrajectory trajectory(exercise, file, o, rows);

    CsvFile out(o.out_path);
    auto it = std::back_inserter(out.buffer());
    const auto label = controller->parameterLabel();
    const auto parameter_count = controller->parameters().size();
    fmt::format_to(it, "t,u_nn_1,u_nn_2,u_sm_1,u_sm_2,s_norm,w_norm");
    for (std::size_t i = 1; i <= parameter_count; ++i) fmt::format_to(it, ",{}_{}", label, i);
    fmt::format_to(it, ",u_1,u_2,u_hold_1,u_hold_2,u_cmd_1,u_cmd_2\n");
    controller->reset();
    for (const auto& row : rows) {
        const ControlOutput c =
            controller->step({row.t, row.q, row.dq, trajectory.next(row.t, config.period)});
        fmt::format_to(it, "{},{},{},{},{},{},{}", row.t, c.u_model[0], c.u_model[1], c.u_robust[0],
                       c.u_robust[1], c.s_norm, c.w_norm);
        for (double p : controller->parameters()) fmt::format_to(it, ",{}", p);
        // The command: the controller's torque and the arm's hold as recorded (the hold is the
        // subject's model, which a replay does not have).
        const Vec2 command = c.u + row.u_hold;
        fmt::format_to(it, ",{},{},{},{},{},{}\n", c.u[0], c.u[1], row.u_hold[0], row.u_hold[1],
                       command[0], command[1]);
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
    addApproachOption(*cmd, options->run.request.approach);
    cmd->add_option("--in", options->in_path, "STATES.csv, one row per 1 ms step")->required();
    cmd->add_option("--out", options->out_path, "OUT.csv for the controller's outputs")->required();
    cmd->add_option("--weights-in", options->run.weights_in,
                    "start from the learned state in FILE");
    cmd->callback([options] { runReplay(*options); });
}

}  // namespace exo::cli
