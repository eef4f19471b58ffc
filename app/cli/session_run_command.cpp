// `session run`: a subject's session through the real-time runtime, recorded in the
// database (1 kHz log, events, metrics), optionally starting from the subject's
// latest learned weights of a completed session, or from those of one named session.
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "app/cli/impedance_print.h"
#include "app/cli/rescue_lines.h"
#include "app/cli/run_options.h"
#include "core/config/controller_factory.h"
#include "core/runtime/log_setup.h"
#include "services/accounts/permission_denied.h"
#include "services/impedance/session_impedance.h"
#include "services/session/session_service.h"

namespace exo::cli {
namespace {

struct SessionRunOptions {
    std::string db;
    std::string subject;
    std::string exercise = "paper";
    services::RunRequest request;  // config, controller, duration, seed, noise
    services::SessionOptions session;
    bool reuse_weights = false;
    std::int64_t weights_from_session = 0;  // 0: not given
    RunOptions::Commissioning commissioning;
};

// "learned weights version 2 (id 2), learned in session 1 (completed)"
std::string weightsName(const db::WeightsRecord& w) {
    std::string text = fmt::format("learned weights version {} (id {})", w.version, w.id);
    if (!w.session_id) return text + ", from no session";
    return text + fmt::format(", learned in session {} ({})", *w.session_id,
                              w.session_status ? db::toString(*w.session_status) : "unknown");
}

void printStartingWeights(const SessionRunOptions& o, const services::RecordedSession& r) {
    for (const auto& why : r.weights_refused) fmt::print("  {}\n", why);
    for (const auto& w : r.weights_unfinished) {
        fmt::print(
            "  {} not offered: that session did not complete (--weights-from-session {} "
            "starts from it on purpose)\n",
            weightsName(w), w.session_id.value_or(0));
    }
    if (!o.reuse_weights && o.weights_from_session == 0) return;
    if (!r.initial_weights) {
        fmt::print("  started from scratch: no learned weights of a completed session fit\n");
        return;
    }
    fmt::print("  started from {}{}\n", weightsName(*r.initial_weights),
               r.initial_weights->fromFinishedSession()
                   ? ""
                   : ": chosen on purpose, although that session did not complete");
}

// A session that went on while its clinic server was away: what happened, and where it is.
void printServerLoss(const services::RecordedSession& r, const std::string& uri) {
    const db::ServerLoss& loss = r.server_loss;
    const db::RecorderStats& rec = r.recorder;
    fmt::print(
        "  the clinic server went away at t = {:.3f} s ({}): the session went on, recorded on "
        "this station\n  {} samples in {} chunks committed on the server before, {} samples "
        "in {} chunks after in the rescue file\n",
        loss.at_t, loss.reason, rec.samples_written, rec.chunks_written, rec.samples_rescued,
        rec.chunks_rescued);
    if (loss.back) {
        fmt::print("  the server was back at t = {:.3f} s: {}\n", loss.back_at_t,
                   loss.relocked ? "the session's locks were taken again"
                   : loss.relock_refused.empty()
                       ? "nothing to lock"
                       : "its locks could not be taken again: " + loss.relock_refused);
    }
    if (r.rescue_imported) {
        fmt::print(
            "  brought into the server from the rescue file: session {} closed there with {} "
            "samples in {} chunks and {} events after its own\n  the file is now {}\n",
            r.rescue_imported->session_id, r.rescue_imported->samples, r.rescue_imported->chunks,
            r.rescue_imported->events, r.rescue_path);
    } else {
        fmt::print(
            "  its log, end and learned weights wait in the rescue file {} ({}): they go into "
            "the server by themselves before this station's next session, or now with: "
            "exorehab-cli db import-rescue --db {}\n",
            r.rescue_path, r.rescue_not_imported, uri);
    }
}

void runSessionRun(SessionRunOptions o) {
    setUpLogging(false);
    OpenedDatabase opened = openDatabaseAs(o.db);
    db::Database& database = opened.database;
    accounts::require(opened.actor, accounts::Permission::RunSession);
    o.session.user = accounts::auditUser(opened.actor);
    o.commissioning.applyTo(o.session);
    // What this station kept for its clinic server while it was away goes in first.
    importPendingRescuesSaying(database, opened.actor);
    const services::StoredRun stored =
        services::resolveStoredRun(database, o.subject, o.exercise, o.request);
    auto controller = makeController(stored.run.config, stored.run.plant);
    o.session.command = "session run";
    services::SessionControl control;
    const db::WeightsChoice weights = o.weights_from_session > 0
                                          ? db::WeightsChoice::fromSession(o.weights_from_session)
                                          : db::WeightsChoice::reuse(o.reuse_weights);
    const services::RecordedReport r = services::runRecordedSessionAndEstimate(
        database, stored, weights, *controller, o.session, control);
    printStartingWeights(o, r.recorded);
    const TrackingSummary& summary = r.session.summary;
    fmt::print("session {} ({}, {}, {}): {}: {}\n", r.recorded.session_id, stored.subject.code,
               o.exercise, controller->kind(), db::toString(r.recorded.status),
               r.recorded.end_reason);
    const db::RecorderStats& rec = r.recorded.recorder;
    if (r.recorded.file_moved) {
        // Nothing reached the file at the path: say where the session is instead.
        if (r.recorded.rescue_path.empty()) {
            fmt::print(
                "  the database file was removed or replaced: nothing of this session "
                "was kept\n");
        } else {
            fmt::print(
                "  the database file was removed or replaced: {} samples in {} chunks and the "
                "learned weights kept in the rescue file {}\n  bring them back with: "
                "exorehab-cli db import-rescue {} --db {}\n",
                rec.samples_rescued, rec.chunks_rescued, r.recorded.rescue_path,
                r.recorded.rescue_path, database.path());
        }
    } else if (r.recorded.server_loss.lost) {
        printServerLoss(r.recorded, database.path());
    } else {
        fmt::print("  {} samples in {} chunks recorded", rec.samples_written, rec.chunks_written);
    }
    if (!r.recorded.close_error.empty()) {
        // It ran: say what happened to it and where what it learned is, not "could not start".
        fmt::print("\n  {}\n", r.recorded.close_error);
        if (!r.recorded.rescue_path.empty()) {
            fmt::print(
                "  its end, its log and the learned weights are kept in the rescue file {}\n  "
                "bring them back with: exorehab-cli db import-rescue {} --db {}\n",
                r.recorded.rescue_path, r.recorded.rescue_path, database.path());
        }
    }
    fmt::print("{}peak ||s|| {:.4f}; RMS error after 10 s {:.5f} / {:.5f} rad\n",
               r.recorded.file_moved || r.recorded.server_loss.lost ? "  " : "; ",
               summary.peak_s_norm, summary.rms_error_after_settle[0],
               summary.rms_error_after_settle[1]);
    if (r.recorded.rescue_imported && r.recorded.rescue_imported->weights_version) {
        fmt::print("  learned weights saved as version {} (from the rescue file)\n",
                   *r.recorded.rescue_imported->weights_version);
    } else if (r.recorded.saved_weights) {
        fmt::print("  learned weights saved as version {}{}\n", r.recorded.saved_weights->version,
                   r.recorded.status == db::SessionStatus::Completed ? ""
                   : r.recorded.status == db::SessionStatus::Stopped
                       ? " (offered next time as those of a stopped session)"
                       : " (kept, but not offered by default: the session did not complete)");
    } else if (!r.recorded.weights_not_saved.empty()) {
        fmt::print("  learned weights not saved: {}\n", r.recorded.weights_not_saved);
    }
    printSessionImpedance(r);
    if (!r.recorded.close_error.empty()) throw std::runtime_error(r.recorded.close_error);
    if (r.recorded.server_loss.lost && !r.recorded.rescue_imported) {
        throw std::runtime_error(
            fmt::format("session {} is not yet on the server: it waits in the rescue file {}",
                        r.recorded.session_id, r.recorded.rescue_path));
    }
    // The therapist's Stop is an end they asked for, not a failure.
    if (!db::ranToItsEnd(r.recorded.status)) {
        throw std::runtime_error(fmt::format("session {} {}: {}", r.recorded.session_id,
                                             db::toString(r.recorded.status),
                                             r.recorded.end_reason));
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
    cmd->add_option("--backend", o->session.backend, "sim, can-emulated or can:IFACE")
        ->capture_default_str();
    cmd->add_flag("--realtime", o->session.realtime,
                  "pace the loop by the wall clock (SCHED_FIFO and mlockall when permitted)");
    cmd->add_option("--duration", o->request.duration,
                    "S: seconds to run (default: the exercise's)")
        ->check(CLI::PositiveNumber);
    CLI::Option* reuse = cmd->add_flag(
        "--reuse-weights", o->reuse_weights,
        "start from the subject's latest learned weights of a completed session that fit the "
        "controller");
    cmd->add_option("--weights-from-session", o->weights_from_session,
                    "ID: start from the weights learned in this session of the subject, even "
                    "one that did not complete")
        ->check(CLI::PositiveNumber)
        ->excludes(reuse);
    cmd->add_option("--config", o->request.config_path, configOptionHelp());
    addApproachOption(*cmd, o->request.approach);
    cmd->add_option("--seed", o->request.seed, "seed of the measurement noise")
        ->capture_default_str();
    cmd->add_option("--velocity-noise", o->request.velocity_noise, "SIGMA, rad/s")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--controller", o->request.controller,
                    "nn-itsm|berghuis|berghuis-known|slotine-li|pd (default: the config's)");
    cmd->add_option("--drives", o->session.drives_path, "CAN backends: drive config FILE.yaml");
    cmd->add_option("--can-log", o->session.can_log_path,
                    "CAN backends: every frame in candump log format to FILE");
    cmd->add_option("--inject", o->session.injections,
                    "NAME@SECONDS: estop, nan, or a backend fault");
    addCommissioningOptions(*cmd, o->commissioning);
    cmd->callback([o] { runSessionRun(*o); });
}

}  // namespace exo::cli
