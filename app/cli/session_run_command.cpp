// `session run`: a subject's session through the real-time runtime, recorded in the
// database (1 kHz log, events, metrics), optionally starting from the subject's
// latest matching learned weights.
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "app/cli/session_runtime_body.h"
#include "core/config/controller_factory.h"
#include "core/config/session_config.h"
#include "core/runtime/log_setup.h"
#include "core/runtime/telemetry_record.h"
#include "db/exercise_repository.h"
#include "db/session_recording.h"
#include "db/subject_repository.h"

namespace exo::cli {
namespace {

struct SessionRunOptions {
    std::string db;
    std::string subject;
    std::string exercise = "paper";
    std::string backend = "sim";
    std::string config_path;
    bool realtime = false;
    bool reuse_weights = false;
    std::optional<double> duration;
    std::uint64_t seed = 1;
    std::optional<double> velocity_noise;
    std::vector<std::string> injections;
};

std::string fileText(const std::string& path) {
    std::ifstream in(path);
    if (!in) return {};
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// What ran, as YAML: the options that shape the run and the config file's text.
std::string configSnapshot(const SessionRunOptions& o, const ResolvedRun& run) {
    const std::string source = o.config_path.empty() ? EXOREHAB_DEFAULT_CONFIG : o.config_path;
    YAML::Emitter out;
    out << YAML::BeginMap;
    out << YAML::Key << "controller_kind" << YAML::Value << run.config.controller_kind;
    out << YAML::Key << "backend" << YAML::Value << o.backend;
    out << YAML::Key << "realtime" << YAML::Value << o.realtime;
    out << YAML::Key << "duration" << YAML::Value << run.duration;
    out << YAML::Key << "seed" << YAML::Value << o.seed;
    out << YAML::Key << "velocity_noise" << YAML::Value
        << run.config.plant.sensor.velocity_noise_sigma;
    out << YAML::Key << "subject_body" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << run.subject.body->body_mass << run.subject.body->height << YAML::EndSeq;
    out << YAML::Key << "injections" << YAML::Value << YAML::Flow << o.injections;
    out << YAML::Key << "config_file" << YAML::Value << source;
    const std::string text = fileText(source);
    out << YAML::Key << "config" << YAML::Value;
    if (text.empty()) {
        out << "(built-in defaults: the file could not be read)";
    } else {
        out << YAML::Literal << text;
    }
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

// The device's limits narrowed to the range of motion the therapist allows.
std::array<JointLimits, kJoints> subjectLimits(const db::Subject& s,
                                               std::array<JointLimits, kJoints> l) {
    for (int j = 0; j < kJoints; ++j) {
        if (!s.rom[j]) continue;
        l[j].position_min = s.rom[j]->min;
        l[j].position_max = s.rom[j]->max;
    }
    return l;
}

void runSessionRun(const SessionRunOptions& o) {
    setUpLogging(false);
    db::Database database = openDatabase(o.db);
    const db::Subject subject = db::SubjectRepository(database.connection()).getByCode(o.subject);
    const db::ExerciseRecord exercise =
        db::ExerciseRepository(database.connection()).getByName(o.exercise);

    ResolvedRun run;
    if (!o.config_path.empty()) run.config = loadRunConfig(o.config_path);
    if (o.velocity_noise) run.config.plant.sensor.velocity_noise_sigma = *o.velocity_noise;
    run.config.plant.validate();
    run.subject = SubjectSpec{subject.code, subject.body()};
    run.plant.kind = PlantKind::Exo;  // sessions drive the exoskeleton worn by the subject
    run.plant.params = run.config.plant;
    run.plant.subject = run.subject;
    run.exercise = exercise.exercise;
    const auto limits = subjectLimits(subject, run.config.plant.limits);
    try {
        validateExercise(run.exercise, limits);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(
            fmt::format("exercise '{}' does not fit subject {}'s allowed range of motion: {}",
                        o.exercise, subject.code, e.what()));
    }
    run.duration = o.duration ? *o.duration : run.exercise.duration;

    SessionParams params = loadSessionParams(o.config_path, limits);
    params.realtime = o.realtime;
    params.safety.watchdog_enabled = o.realtime;
    auto controller = makeController(run.config, run.plant);
    SessionBackend backend = makeSessionBackend(o.backend, run, o.seed);
    const InjectionPlan plan = parseInjections(o.injections, backend.injector);
    TelemetryRing telemetry(params.telemetry_capacity);
    EventRing events(params.event_capacity);
    TrackingMetrics metrics(params.period, run.config.nn_itsm.delta,
                            backend.hardware->torqueLimits());

    db::SessionRequest request;
    request.subject = subject;
    request.exercise = exercise;
    request.config_snapshot = configSnapshot(o, run);
    request.backend = o.backend;
    request.realtime = o.realtime;
    request.reuse_weights = o.reuse_weights;
    request.recorder.on_sample = [&metrics](const TelemetrySample& s) {
        metrics.onStep(toStepRecord(s));
    };
    request.recorder.on_event = [](const SessionEvent& e) {
        if (e.code == EventCode::StateChanged) {
            spdlog::info("t={:.3f} s {}", e.t, e.message.data());
        } else {
            spdlog::warn("t={:.3f} s {}: {}", e.t, toString(e.code), e.message.data());
        }
    };
    const auto body = runtimeSessionBody({run, params, backend, plan, metrics});
    const db::RecordedSession r =
        db::recordSession(database, request, *controller, telemetry, events, body);

    for (const auto& why : r.weights_refused) fmt::print("  {}\n", why);
    if (o.reuse_weights) {
        fmt::print("  started from {}\n",
                   r.initial_weights
                       ? fmt::format("learned weights version {} (id {})",
                                     r.initial_weights->version, r.initial_weights->id)
                       : std::string("scratch: no matching learned weights"));
    }
    const TrackingSummary summary = metrics.summary();
    fmt::print("session {} ({}, {}, {}): {}: {}\n", r.session_id, subject.code, o.exercise,
               controller->kind(), db::toString(r.status), r.end_reason);
    fmt::print(
        "  {} samples in {} chunks recorded; peak ||s|| {:.4f}; RMS error after 10 s "
        "{:.5f} / {:.5f} rad\n",
        r.recorder.samples_written, r.recorder.chunks_written, summary.peak_s_norm,
        summary.rms_error_after_settle[0], summary.rms_error_after_settle[1]);
    if (r.saved_weights)
        fmt::print("  learned weights saved as version {}\n", r.saved_weights->version);
    if (r.status != db::SessionStatus::Completed) {
        throw std::runtime_error(
            fmt::format("session {} {}: {}", r.session_id, db::toString(r.status), r.end_reason));
    }
}

}  // namespace

void addSessionRunCommand(CLI::App& session) {
    auto o = std::make_shared<SessionRunOptions>();
    CLI::App* cmd = session.add_subcommand(
        "run", "run and record a session of a subject through the real-time runtime");
    addDbOption(*cmd, o->db);
    cmd->add_option("--subject", o->subject, "CODE of a stored subject")->required();
    cmd->add_option("--exercise", o->exercise, "NAME of a stored exercise")->capture_default_str();
    cmd->add_option("--backend", o->backend, "sim, can-emulated or can:IFACE")
        ->capture_default_str();
    cmd->add_flag("--realtime", o->realtime,
                  "pace the loop by the wall clock (SCHED_FIFO and mlockall when permitted)");
    cmd->add_option("--duration", o->duration, "S: seconds to run (default: the exercise's)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--reuse-weights", o->reuse_weights,
                  "start from the subject's latest learned weights that fit the controller");
    cmd->add_option("--config", o->config_path,
                    "FILE.yaml with controller, plant and session parameters");
    cmd->add_option("--seed", o->seed, "seed of the measurement noise")->capture_default_str();
    cmd->add_option("--velocity-noise", o->velocity_noise, "SIGMA, rad/s")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--inject", o->injections, "NAME@SECONDS: estop, nan, or a backend fault");
    cmd->callback([o] { runSessionRun(*o); });
}

}  // namespace exo::cli
