#include <chrono>
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/simulate_run.h"
#include "app/cli/summary_json.h"
#include "app/cli/weights_file.h"
#include "core/config/controller_factory.h"
#include "core/io/telemetry_csv.h"
#include "core/sim/closed_loop.h"

namespace exo::cli {

SimulationResult simulateRun(const ResolvedRun& run, Controller& controller, std::uint64_t seed,
                             const std::string& csv_path) {
    const double dt = run.config.nn_itsm.dt;
    Simulator sim(run.config.plant, run.subject, dt, seed);
    SimulationResult result;
    result.delta = run.config.nn_itsm.delta;
    result.torque_limits = sim.torqueLimits();
    TrackingMetrics metrics(dt, result.delta, result.torque_limits);
    std::vector<StepObserver*> observers{&metrics};
    std::optional<TelemetryCsvWriter> csv;
    if (!csv_path.empty()) {
        csv.emplace(csv_path, controller.parameterLabel(),
                    static_cast<int>(controller.parameters().size()));
        observers.push_back(&*csv);
    }
    const auto start = std::chrono::steady_clock::now();
    runClosedLoop(sim, controller, run.exercise, run.duration, observers);
    result.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (csv) csv->close();
    result.summary = metrics.summary();
    return result;
}

namespace {

void printSummary(const std::string& subject, const SimulationResult& r) {
    const auto& s = r.summary;
    fmt::print("subject {}: {} steps in {:.3f} s ({:.0f}x real time)\n", subject, s.steps,
               r.wall_time_s, s.duration / r.wall_time_s);
    fmt::print("  RMS error after 10 s: shoulder {:.5f} rad, elbow {:.5f} rad\n",
               s.rms_error_after_settle[0], s.rms_error_after_settle[1]);
    const double last = s.last_time_s_at_or_above_delta;
    fmt::print("  peak |u|: {:.2f} / {:.2f} N m (limits {:.1f} / {:.1f}); peak ||s|| {:.3f}; "
               "last ||s|| >= delta: {}\n",
               s.peak_abs_u[0], s.peak_abs_u[1], r.torque_limits[0], r.torque_limits[1],
               s.peak_s_norm, last < 0.0 ? std::string("never") : fmt::format("{:.3f} s", last));
}

void runSimulate(const RunOptions& o) {
    const ResolvedRun run = resolveRun(o);
    auto controller = makeController(run.config);
    if (!o.weights_in.empty()) {
        try {
            controller->loadLearnedState(readBinaryFile(o.weights_in));
        } catch (const std::exception& e) {
            throw std::runtime_error(fmt::format("--weights-in {}: {}", o.weights_in, e.what()));
        }
    }
    const SimulationResult r = simulateRun(run, *controller, o.seed, o.csv_path);
    if (!o.weights_out.empty()) writeBinaryFile(o.weights_out, controller->saveLearnedState());
    printSummary(run.subject.label, r);
    if (!o.json_path.empty()) {
        nlohmann::json j = summaryToJson(r.summary, r.delta, r.torque_limits);
        j["command"] = "simulate";
        j["subject"] = run.subject.label;
        j["exercise"] = run.exercise.name;
        j["controller"] = std::string(controller->kind());
        j["seed"] = o.seed;
        j["velocity_noise"] = run.config.plant.sensor.velocity_noise_sigma;
        j["weights_in"] = o.weights_in;
        j["wall_time_s"] = r.wall_time_s;
        j["realtime_factor"] = r.summary.duration / r.wall_time_s;
        writeJsonFile(o.json_path, j);
    }
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    CLI::App* cmd = app.add_subcommand(
        "simulate", "run an exercise on the simulated exoskeleton, headless, faster than real time");
    addSimulationOptions(*cmd, *options);
    cmd->callback([options] { runSimulate(*options); });
}

}  // namespace exo::cli
