// `exorehab`: the therapist's desktop application. A thin caller: the options, the
// display, the language and the database; the window is ui/app's MainWindow.
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>

#include <QApplication>
#include <QMessageBox>
#include <QUndoStack>

#include <spdlog/spdlog.h>

#include "app/gui/gui_options.h"
#include "app/version/version_text.h"
#include "core/runtime/log_setup.h"
#include "core/runtime/realtime_setup.h"
#include "db/database.h"
#include "db/station_name.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/accounts/sign_in_flow.h"
#include "ui/app/common/app_context.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/device/device_page.h"
#include "ui/app/session/session_page.h"
#include "ui/app/window/app_settings.h"
#include "ui/app/window/main_window.h"
#include "ui/app/window/translation.h"
#include "ui/app/window/window_access.h"

namespace {

// The reason on stderr and in a dialog: the therapist may have started it from a menu.
int failToOpen(const QString& path, const QString& reason) {
    std::fprintf(stderr, "exorehab: cannot open the database '%s': %s\n",
                 path.toLocal8Bit().constData(), reason.toLocal8Bit().constData());
    QMessageBox box(
        QMessageBox::Critical,
        QCoreApplication::translate("exorehab", "ExoRehab cannot open its database"),
        QCoreApplication::translate("exorehab", "The database %1 cannot be opened:\n\n%2")
            .arg(path, reason));
    box.setObjectName(QStringLiteral("databaseErrorBox"));
    box.exec();
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    // Before Qt starts any thread: the GUI and its helpers stay off the session's CPU.
    exo::keepOffLastCpu();
    const exo::gui::ParsedOptions parsed = exo::gui::parseGuiOptions(argc, argv);
    if (!parsed.error.empty()) {
        std::fprintf(stderr, "exorehab: %s\n", parsed.error.c_str());
        return 1;
    }
    const std::string program = exo::gui::invokedAs(argv[0]);
    if (parsed.options.help) {
        std::fputs(exo::gui::guiUsage(program).c_str(), stdout);
        return 0;
    }
    if (parsed.options.version) {
        std::puts(exo::build::versionLine("exorehab").c_str());
        return 0;
    }
    // Before QApplication: without a display Qt would abort with a core dump.
    if (const std::string message = exo::gui::missingDisplayMessage(program); !message.empty()) {
        std::fputs(message.c_str(), stderr);
        return 1;
    }

    // The GUI logs where the CLI does: $XDG_DATA_HOME/exorehab/logs/exorehab.log.
    try {
        exo::setUpLogging(false);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "exorehab: no log file (%s); logging to the console only\n", e.what());
    }
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("ExoRehab"));
    QCoreApplication::setApplicationName(QStringLiteral("exorehab"));
    QCoreApplication::setApplicationVersion(
        QString::fromStdString(exo::build::versionLine("exorehab")));
    {
        // --lang, remembered; without it the last one given, or the system's.
        exo::ui::AppSettings settings;
        QString lang = QString::fromStdString(parsed.options.lang);
        if (lang.isEmpty()) lang = settings.language();
        settings.setLanguage(lang);
        exo::ui::installTranslation(app, lang);
    }

    // --db, remembered once it opened; without it the last one given, else the default file.
    std::string path = parsed.options.db;
    const bool given = !path.empty();
    exo::ui::AppSettings settings;
    // The station's name before the database opens (its sessions, locks and audit rows name it).
    const std::string station = parsed.options.station.empty()
                                    ? settings.stationName().toStdString()
                                    : parsed.options.station;
    if (!station.empty()) {
        try {
            exo::db::setStationName(station);
        } catch (const std::invalid_argument& e) {  // a setting edited by hand
            std::fprintf(stderr, "exorehab: the setting station.name: %s\n", e.what());
            return 1;
        }
        if (!parsed.options.station.empty())
            settings.setStationName(QString::fromStdString(station));
    }
    spdlog::info("station {}", exo::db::stationName());
    if (!given) path = settings.database().toStdString();
    const bool remembered = !given && !path.empty();
    std::unique_ptr<exo::db::Database> database;
    try {
        if (path.empty()) path = exo::db::defaultDatabasePath();
        database = std::make_unique<exo::db::Database>(path);
    } catch (const std::exception& e) {
        QString reason = QString::fromUtf8(e.what());
        if (remembered) {
            reason += QCoreApplication::translate(
                "exorehab",
                "\n\nExoRehab remembered this database from an earlier start with --db. To open "
                "another, start it with --db FILE or --db postgresql://HOST/DATABASE.");
        }
        return failToOpen(QString::fromStdString(path), reason);
    }
    spdlog::info("database {} ({}, schema version {})", path,
                 given ? "--db" : (remembered ? "remembered from an earlier --db" : "the default"),
                 database->openReport().version_after);
    spdlog::default_logger()->flush();  // which database a station opened, kept whatever follows
    if (given) {
        settings.setDatabase(QString::fromStdString(path));
        settings.sync();  // kept even if the application is killed, not closed
    }
    if (const int n = database->openReport().sessions_interrupted; n > 0) {
        std::fprintf(stderr, "exorehab: %d session(s) left running by a crash marked interrupted\n",
                     n);
    }

    exo::ui::DatabaseWorker worker(*database);
    QUndoStack undo;
    exo::ui::CurrentUser user;
    exo::ui::AppContext context{*database, worker, undo, user};
    // The first administrator (on a database without an account), then the login: before
    // the window, so nothing of the subjects is shown to someone not logged in.
    std::unique_ptr<exo::ui::MainWindow> window;
    exo::ui::SignInFlow sign_in(context);
    QObject::connect(&sign_in, &exo::ui::SignInFlow::cancelled, &app, &QApplication::quit,
                     Qt::QueuedConnection);
    QObject::connect(&sign_in, &exo::ui::SignInFlow::signedIn, &app, [&] {
        window = std::make_unique<exo::ui::MainWindow>(context);
        window->sessionPage()->setConfigPath(QString::fromStdString(parsed.options.config));
        window->sessionPage()->setInjections(parsed.options.injections);
        if (parsed.options.idle_lock_minutes)
            window->access()->setIdleTimeout(std::chrono::milliseconds(
                static_cast<long long>(*parsed.options.idle_lock_minutes * 60'000.0)));
        window->devicePage()->setConfigPath(QString::fromStdString(parsed.options.config));
        window->show();
        // At login, before any session: the station check (the Device page shows its result
        // and a session waits for its end, about 10 s).
        window->devicePage()->checkStation();
    });
    sign_in.start();
    const int status = app.exec();
    window.reset();  // before the worker and the database it uses
    return status;
}
