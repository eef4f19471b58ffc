#include <chrono>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/cli/commands.h"
#include "app/cli/session_backend.h"
#include "app/cli/simulate_run.h"
#include "app/cli/summary_json.h"
#include "app/cli/weights_file.h"
#include "core/config/controller_factory.h"
#include "core/exercise/line_trajectory.h"
#include "core/io/telemetry_csv.h"
#include "core/metrics/parameter_drift.h"
#include "core/sim/closed_loop.h"
#include "hal/hardware_backend.h"
#include "hal/hardware_loop.h"

namespace exo::cli {

namespace {

// The hardware behind a session (--backend sim|can-emulated|can:IFACE), its CAN log.
hal::HardwareBackend makeBackend(const ResolvedRun& run, std::uint64_t seed, const RunOptions& o) {
    return makeSessionBackend(o.backend, run, seed, o.drives_path, !o.can_log_path.empty());
}

SimulationResult simulateOnBackend(const ResolvedRun& run, Controller& controller,
                                   std::uint64_t seed, const RunOptions& o) {
    const double dt = run.config.nn_itsm.dt;
    hal::HardwareBackend backend = makeBackend(run, seed, o);
    SimulationResult result;
    result.delta = run.config.nn_itsm.delta;
    result.torque_limits = backend.hardware->torqueLimits();
    TrackingMetrics metrics(dt, result.delta, result.torque_limits);
    ParameterDrift drift(run.drift_from);
    std::vector<StepObserver*> observers{&metrics, &drift};
    std::optional<TelemetryCsvWriter> csv;
    if (!o.csv_path.empty()) {
        csv.emplace(o.csv_path, controller.parameterLabel(),
                    static_cast<int>(controller.parameters().size()));
        observers.push_back(&*csv);
    }
    std::optional<hal::CandumpWriter> can_log;
    if (backend.frames != nullptr) {
        can_log.emplace(o.can_log_path, backend.interface_name, *backend.frames);
        observers.push_back(&*can_log);
    }
    const auto start = std::chrono::steady_clock::now();
    const ExerciseTrajectory exercise(run.exercise);
    const LineTrajectory line;
    const Trajectory& trajectory =
        run.line_trajectory ? static_cast<const Trajectory&>(line) : exercise;
    const hal::HardwareLoopResult loop = hal::runHardwareLoop(
        *backend.hardware, controller, trajectory, run.duration, dt, observers);
    result.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (csv) csv->close();
    if (can_log) can_log->close();
    if (loop.faulted) {
        throw std::runtime_error(
            fmt::format("--backend {}: the hardware stopped the session at t = {:.3f} s: {}",
                        o.backend, loop.fault.time, loop.fault.message.data()));
    }
    result.summary = metrics.summary();
    result.parameter_drift = drift.ratePerSecond();
    const auto final_parameters = controller.parameters();
    result.final_parameters.assign(final_parameters.begin(), final_parameters.end());
    return result;
}

}  // namespace

SimulationResult simulateRun(const ResolvedRun& run, Controller& controller, std::uint64_t seed,
                             const std::string& csv_path) {
    RunOptions o;
    o.csv_path = csv_path;
    return simulateOnBackend(run, controller, seed, o);
}

namespace {

std::string plantLabel(const ResolvedRun& run) {
    if (run.plant.kind == PlantKind::PayloadArm) {
        return fmt::format("payload-arm ({} kg)", run.plant.payload_arm.payload);
    }
    return "subject " + run.subject.label;
}

void printDrift(const ResolvedRun& run, const SimulationResult& r) {
    if (r.final_parameters.empty()) return;
    fmt::print("  parameters at the end: {:.5g}\n", fmt::join(r.final_parameters, ", "));
    if (r.parameter_drift.empty()) return;
    fmt::print("  parameter drift from {} s: {:.5g} per s\n", run.drift_from,
               fmt::join(r.parameter_drift, ", "));
}

void printSummary(const std::string& subject, const SimulationResult& r) {
    const auto& s = r.summary;
    fmt::print("{}: {} steps in {:.3f} s ({:.0f}x real time)\n", subject, s.steps, r.wall_time_s,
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
}

void runSimulate(const RunOptions& o) {
    const ResolvedRun run = resolveRun(o);
    auto controller = makeController(run.config, run.plant);
    if (!o.weights_in.empty()) {
        try {
            controller->loadLearnedState(readBinaryFile(o.weights_in));
        } catch (const std::exception& e) {
            throw std::runtime_error(fmt::format("--weights-in {}: {}", o.weights_in, e.what()));
        }
    }
    const SimulationResult r = simulateOnBackend(run, *controller, o.seed, o);
    if (!o.weights_out.empty()) writeBinaryFile(o.weights_out, controller->saveLearnedState());
    printSummary(plantLabel(run), r);
    printDrift(run, r);
    if (!o.json_path.empty()) {
        nlohmann::json j = summaryToJson(r.summary, r.delta, r.torque_limits);
        j["command"] = "simulate";
        j["subject"] = run.subject.label;
        j["exercise"] = run.exercise.name;
        j["controller"] = std::string(controller->kind());
        j["plant"] = plantKindName(run.plant.kind);
        j["trajectory"] = run.line_trajectory ? "line" : "exercise";
        if (run.plant.kind == PlantKind::PayloadArm) j["payload"] = run.plant.payload_arm.payload;
        j["final_parameters"] = r.final_parameters;
        j["parameter_drift_from_s"] = run.drift_from;
        j["parameter_drift_per_s"] = r.parameter_drift;
        j["seed"] = o.seed;
        j["backend"] = o.backend;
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
        "simulate",
        "run an exercise on the simulated exoskeleton, headless, faster than real time");
    addSimulationOptions(*cmd, *options);
    addPlantOptions(*cmd, *options);
    cmd->add_option("--backend", options->backend,
                    "sim (the simulator), can-emulated (CANopen over an in-process bus to two "
                    "emulated EPOS2 drives) or can:IFACE (SocketCAN, e.g. can:can0)")
        ->capture_default_str();
    cmd->add_option("--can-log", options->can_log_path,
                    "CAN backends: write every frame sent and received to FILE (candump -l "
                    "format)");
    cmd->add_option("--drives", options->drives_path,
                    "CAN backends: FILE.yaml with node ids and joint <-> motor units (default: "
                    "those of the plant; see resources/config/drives.yaml)");
    cmd->callback([options] { runSimulate(*options); });
}

}  // namespace exo::cli
