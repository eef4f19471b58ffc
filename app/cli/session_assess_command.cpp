// `session assess` (the passive stretch assessment of a stored subject, recorded as a session
// of kind "assessment", its joint impedance stored and printed) and `session estimate` (the
// joint impedance fitted from any recorded session's log).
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
#include "services/impedance/impedance_estimate.h"
#include "services/impedance/impedance_record.h"
#include "services/impedance/session_impedance.h"
#include "services/impedance/stored_assessment.h"
#include "services/session/session_json.h"
#include "services/session/session_service.h"

namespace exo::cli {

void addSessionAssessCommands(CLI::App& session);

namespace {

struct AssessOptions {
    std::string db;
    std::string subject;
    services::RunRequest request;
    services::SessionOptions session;
    RunOptions::Commissioning commissioning;
};

void runAssess(AssessOptions o) {
    setUpLogging(false);
    o.commissioning.applyTo(o.session);
    // Run by whoever logged in, as `session run` is: their permission, their name on its rows.
    OpenedDatabase opened = openDatabaseAs(o.db);
    db::Database& database = opened.database;
    accounts::require(opened.actor, accounts::Permission::RunSession);
    o.session.user = accounts::auditUser(opened.actor);
    // What this station kept for its clinic server while it was away goes in first.
    importPendingRescuesSaying(database, opened.actor);
    const services::StoredRun stored =
        services::resolveStoredAssessment(database, o.subject, o.request);
    auto controller = makeController(stored.run.config, stored.run.plant);
    o.session.command = "session assess";
    services::SessionControl control;
    const services::RecordedReport r = services::runRecordedSessionAndEstimate(
        database, stored, db::WeightsChoice::reuse(false), *controller, o.session, control);
    fmt::print("session {} ({}, passive stretch assessment, {}): {}: {}\n", r.recorded.session_id,
               stored.subject.code, controller->kind(), db::toString(r.recorded.status),
               r.recorded.end_reason);
    printSessionImpedance(r);
    if (!r.recorded.close_error.empty()) {
        throw std::runtime_error(r.recorded.close_error +
                                 (r.recorded.rescue_path.empty()
                                      ? std::string()
                                      : "; kept in the rescue file " + r.recorded.rescue_path));
    }
    if (r.recorded.server_loss.lost) {
        if (!r.recorded.rescue_imported) {
            throw std::runtime_error(fmt::format(
                "the clinic server went away during session {}: it waits in the rescue file {} "
                "({}), imported by itself before this station's next session",
                r.recorded.session_id, r.recorded.rescue_path, r.recorded.rescue_not_imported));
        }
        fmt::print(
            "  the clinic server went away at t = {:.3f} s; the session went on and was "
            "brought into it from the rescue file\n",
            r.recorded.server_loss.at_t);
    }
    if (r.recorded.status != db::SessionStatus::Completed) {
        throw std::runtime_error(fmt::format("session {} {}: {}", r.recorded.session_id,
                                             db::toString(r.recorded.status),
                                             r.recorded.end_reason));
    }
}

struct EstimateOptions {
    std::string db;
    std::int64_t id = 0;
    std::string json;
};

void runEstimate(const EstimateOptions& o) {
    db::Database database = openDatabase(o.db);
    const services::ImpedanceEstimate e = services::estimateStoredSession(database, o.id);
    const db::StoredImpedance stored = services::storedImpedance(o.id, e);
    fmt::print("session {}: joint impedance from {} (95 % intervals):\n", o.id,
               e.from_assessment ? "a passive stretch assessment" : "an ordinary session");
    printImpedance(stored);
    if (!o.json.empty()) {
        services::writeJsonFile(o.json, services::impedanceJson(e));
        fmt::print("  written to {}\n", o.json);
    }
}

}  // namespace

void addSessionAssessCommands(CLI::App& session) {
    auto a = std::make_shared<AssessOptions>();
    CLI::App* assess = session.add_subcommand(
        "assess",
        "run the passive stretch assessment of a stored subject as a recorded session and "
        "store and print the joint impedance it measured");
    addDbOption(*assess, a->db);
    assess->add_option("--subject", a->subject, "CODE of a stored subject")->required();
    assess->add_option("--backend", a->session.backend, "sim, can-emulated or can:IFACE")
        ->capture_default_str();
    assess->add_flag("--realtime", a->session.realtime,
                     "pace the loop by the wall clock (SCHED_FIFO and mlockall when permitted)");
    assess->add_option("--config", a->request.config_path, configOptionHelp());
    addApproachOption(*assess, a->request.approach);
    assess->add_option("--seed", a->request.seed, "seed of the measurement noise")
        ->capture_default_str();
    assess->add_option("--velocity-noise", a->request.velocity_noise, "SIGMA, rad/s")
        ->check(CLI::NonNegativeNumber);
    assess->add_option("--drives", a->session.drives_path, "CAN backends: drive config FILE.yaml");
    assess->add_option("--can-log", a->session.can_log_path,
                       "CAN backends: every frame in candump log format to FILE");
    assess->add_option("--inject", a->session.injections,
                       "NAME@SECONDS: estop, nan, or a backend fault");
    addCommissioningOptions(*assess, a->commissioning);
    assess->callback([a] { runAssess(*a); });

    auto e = std::make_shared<EstimateOptions>();
    CLI::App* estimate = session.add_subcommand(
        "estimate", "fit the joint impedance of any recorded session from its log");
    addDbOption(*estimate, e->db);
    estimate->add_option("--id", e->id, "N")->required();
    estimate->add_option("--json", e->json,
                         "FILE: {shoulder, elbow: {stiffness, damping, rest_angle, reflex_gain, "
                         "reflex_threshold: {value, ci_low, ci_high}, r2, ...}}, SI units");
    estimate->callback([e] { runEstimate(*e); });
}

}  // namespace exo::cli
