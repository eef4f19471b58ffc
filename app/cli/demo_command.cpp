// `demo`: the paper's protocol (seed 000, section 5) on the three cases of its
// experiments, then a second session of subject 2 that starts from the first's weights.
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "app/cli/run_options.h"
#include "core/config/controller_factory.h"
#include "db/session_repository.h"
#include "services/session/session_service.h"

namespace exo::cli {
namespace {

void printRow(const std::string& label, const services::SessionReport& r) {
    const auto& s = r.summary;
    const double last = s.last_time_s_at_or_above_delta;
    const std::string last_text = last < 0.0 ? "never" : fmt::format("{:.3f}", last);
    fmt::print("{:<22} {:>9.5f} {:>9.5f} {:>8.2f} {:>8.2f} {:>8.3f} {:>9} {:>8.1f}x\n", label,
               s.rms_error_after_settle[0], s.rms_error_after_settle[1], s.peak_abs_u[0],
               s.peak_abs_u[1], s.peak_s_norm, last_text, s.duration / r.wall_time_s);
}

void runDemo(const std::string& config_path, const std::string& db_path) {
    // The application's session database, created on first start in the user's data folder.
    db::Database database = openDatabase(db_path);
    const auto sessions = db::SessionRepository(database.connection()).list();
    fmt::print("ExoRehab: session database {} ({} sessions recorded)\n", database.path(),
               sessions.size());
    fmt::print("Demo: NN-ITSM on the simulated exoskeleton, the protocol of seed 000 (40 s)\n\n");
    fmt::print("{:<22} {:>9} {:>9} {:>8} {:>8} {:>8} {:>9} {:>9}\n", "case", "rms e1", "rms e2",
               "|u1|max", "|u2|max", "||s||max", "last>=d", "speed");
    fmt::print("{:<22} {:>9} {:>9} {:>8} {:>8} {:>8} {:>9}\n", "", "(>10 s)", "(>10 s)", "N m",
               "N m", "", "s");
    std::vector<std::uint8_t> s2_weights;
    const auto simulate = [&](Controller& controller, const services::ResolvedRun& run) {
        services::SessionOptions session;
        session.command = "demo";
        services::SessionControl control;
        return services::runSession(run, controller, session, control);
    };
    for (const char* subject : {"exo", "s1", "s2"}) {
        services::RunRequest request;
        request.subject = subject;
        request.config_path = config_path;
        const services::ResolvedRun run = services::resolveRun(request);
        auto controller = makeController(run.config, run.plant);
        printRow(subject, simulate(*controller, run));
        if (std::string(subject) == "s2") s2_weights = controller->saveLearnedState();
    }
    services::RunRequest request;
    request.subject = "s2";
    request.config_path = config_path;
    const services::ResolvedRun run = services::resolveRun(request);
    auto controller = makeController(run.config, run.plant);
    controller->loadLearnedState(s2_weights);
    printRow("s2, reusing weights", simulate(*controller, run));
    fmt::print(
        "\nRecord a session in the database: exorehab-cli subject add ..., then "
        "exorehab-cli session run --subject CODE --exercise paper\n"
        "More: exorehab-cli --help\n");
}

}  // namespace

void addDemoCommand(CLI::App& app) {
    auto config_path = std::make_shared<std::string>();
    auto db_path = std::make_shared<std::string>();
    CLI::App* cmd =
        app.add_subcommand("demo", "the paper's protocol on exo, s1 and s2, then weight reuse");
    cmd->add_option("--config", *config_path, configOptionHelp());
    addDbOption(*cmd, *db_path);
    cmd->callback([config_path, db_path] { runDemo(*config_path, *db_path); });
}

}  // namespace exo::cli
