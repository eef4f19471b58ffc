// `report --session N --pdf FILE` and `report --subject CODE --pdf FILE`: the PDF reports
// of ui/report, rendered without a display (Qt's offscreen platform unless one is set).
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <QGuiApplication>

#include "app/cli/commands.h"
#include "app/cli/db_cli.h"
#include "services/records/session_records.h"
#include "ui/report/progress_report.h"
#include "ui/report/session_report.h"

namespace exo::cli {
namespace {

struct ReportOptions {
    std::string db;
    std::optional<std::int64_t> session;
    std::optional<std::string> subject;
    std::string pdf;
};

// QPdfWriter needs a QGuiApplication; on a machine with no display the offscreen platform
// draws the same (fonts through fontconfig).
std::unique_ptr<QGuiApplication> guiApplication() {
    if (QCoreApplication::instance() != nullptr) return nullptr;
    if (std::getenv("QT_QPA_PLATFORM") == nullptr) ::setenv("QT_QPA_PLATFORM", "offscreen", 0);
    static int argc = 1;
    static char name[] = "exorehab-cli";
    static char* argv[] = {name, nullptr};
    return std::make_unique<QGuiApplication>(argc, argv);
}

void runReport(const ReportOptions& o) {
    if (o.session.has_value() == o.subject.has_value()) {
        throw std::invalid_argument(
            "give either --session N (one session's report) or --subject CODE (the subject's "
            "progress report)");
    }
    OpenedDatabase opened = openDatabaseAs(o.db);
    db::Database& database = opened.database;
    records::requireExport(opened.actor);
    const auto app = guiApplication();
    const QString path = QString::fromStdString(o.pdf);
    if (o.session) {
        const auto data = report::loadSessionReportData(database, *o.session);
        const auto layout = ui::writeSessionReport(data, path);
        records::recordReportExport(database.connection(), opened.actor,
                                    {o.session, std::nullopt, o.pdf});
        fmt::print("session {} ({}): report of {} pages written to {}\n", *o.session,
                   data.session.subject_code, layout.pages, o.pdf);
        return;
    }
    const auto data = report::loadProgressReportData(database, *o.subject);
    const auto layout = ui::writeProgressReport(data, path);
    records::recordReportExport(database.connection(), opened.actor,
                                {std::nullopt, o.subject, o.pdf});
    fmt::print("subject {}: progress report over {} sessions, {} pages, written to {}\n",
               *o.subject, data.sessions.size(), layout.pages, o.pdf);
}

}  // namespace

void addReportCommand(CLI::App& app) {
    auto o = std::make_shared<ReportOptions>();
    CLI::App* report = app.add_subcommand(
        "report", "a PDF report: one session's (--session) or a subject's progress (--subject)");
    addDbOption(*report, o->db);
    report->add_option("--session", o->session, "N: the session's report");
    report->add_option("--subject", o->subject, "CODE: the subject's progress over sessions");
    report->add_option("--pdf", o->pdf, "FILE: the PDF to write (A4)")->required();
    report->callback([o] { runReport(*o); });
}

}  // namespace exo::cli
