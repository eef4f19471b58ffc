#include "app/gui/gui_options.h"

#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "db/station_name.h"
#include "ui/app/session/window_freeze.h"

namespace exo::gui {
namespace {

bool isEmpty(const char* value) { return value == nullptr || *value == '\0'; }

}  // namespace

std::string guiUsage(const std::string& program) {
    return "Usage: exorehab [--db FILE] [--lang en|fr] [--config FILE] [--inject NAME@S]...\n"
           "                [--idle-lock-minutes M] [--station NAME]\n"
           "\n"
           "ExoRehab: passive-motion rehabilitation sessions on a 2-DOF upper-limb exoskeleton.\n"
           "\n"
           "Options:\n"
           "  --db FILE      the session database: a file, or a clinic server's URI\n"
           "                 (postgresql://HOST/DATABASE); remembered for the next starts\n"
           "                 (default: the same file as exorehab-cli,\n"
           "                 $XDG_DATA_HOME/exorehab/exorehab.sqlite, created on first start)\n"
           "  --lang en|fr   the interface language (default: the system locale)\n"
           "  --config FILE  controller, plant, session and safety parameters for the\n"
           "                 sessions (YAML; keys not given keep their defaults)\n"
           "  --inject NAME@S  a fault in every session, at S s of the exercise: estop,\n"
           "                 nan, stall:MS (the control loop held MS ms), or a backend\n"
           "                 fault, or window-freeze:MS (the window itself blocked MS ms:\n"
           "                 the session must stop smoothly); for testing, repeatable\n"
           "  --idle-lock-minutes M  lock the window after M minutes without input (decimals\n"
           "                 allowed, e.g. 0.1 for tests; default: the setting\n"
           "                 security/idle_lock_minutes, 15). A running session goes on.\n"
           "  --station NAME this station's name in its sessions, locks and audit rows on a\n"
           "                 clinic server; remembered as the setting station.name (default:\n"
           "                 $EXOREHAB_STATION, else the host name)\n"
           "  --version      the version and the commit it was built from\n"
           "  --help         this text\n"
           "\n"
           "Without a display: xvfb-run " +
           program + "\n";
}

ParsedOptions parseGuiOptions(int argc, char** argv) {
    ParsedOptions p;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        auto value = [&](std::string& out) {
            if (const auto eq = arg.find('='); eq != std::string_view::npos) {
                out = std::string(arg.substr(eq + 1));
                return true;
            }
            if (i + 1 >= argc) return false;
            out = argv[++i];
            return true;
        };
        if (arg == "--help" || arg == "-h") {
            p.options.help = true;
        } else if (arg == "--version") {
            p.options.version = true;
        } else if (arg == "--db" || arg.starts_with("--db=")) {
            if (!value(p.options.db) || p.options.db.empty()) {
                p.error = "--db needs a FILE or a URI, e.g. --db ~/exorehab-test.sqlite";
                return p;
            }
        } else if (arg == "--station" || arg.starts_with("--station=")) {
            if (!value(p.options.station)) {
                p.error = "--station needs a NAME, e.g. --station room-2";
                return p;
            }
            if (std::string problem = db::stationNameProblem(p.options.station); !problem.empty()) {
                p.error = "--station: " + problem;
                return p;
            }
        } else if (arg == "--lang" || arg.starts_with("--lang=")) {
            if (!value(p.options.lang) || (p.options.lang != "en" && p.options.lang != "fr")) {
                p.error = "--lang takes en or fr (got '" + p.options.lang + "')";
                return p;
            }
        } else if (arg == "--config" || arg.starts_with("--config=")) {
            if (!value(p.options.config) || p.options.config.empty()) {
                p.error = "--config needs a FILE.yaml, e.g. --config my-session.yaml";
                return p;
            }
        } else if (arg == "--inject" || arg.starts_with("--inject=")) {
            std::string injection;
            if (!value(injection) || injection.find('@') == std::string::npos) {
                p.error = "--inject needs NAME@SECONDS, e.g. --inject stall:30@5";
                return p;
            }
            try {
                exo::ui::WindowFreeze::parse(injection);  // the GUI's own: checked here
            } catch (const std::invalid_argument& e) {
                p.error = e.what();
                return p;
            }
            p.options.injections.push_back(injection);
        } else if (arg == "--idle-lock-minutes" || arg.starts_with("--idle-lock-minutes=")) {
            std::string text;
            char* end = nullptr;
            const double m = value(text) ? std::strtod(text.c_str(), &end) : 0.0;
            if (text.empty() || end == nullptr || *end != '\0' || !(m > 0.0) || m > 1440.0) {
                p.error =
                    "--idle-lock-minutes takes a number of minutes above 0 and up to 1440, "
                    "e.g. --idle-lock-minutes 15 (got '" +
                    text + "')";
                return p;
            }
            p.options.idle_lock_minutes = m;
        } else {
            p.error = "unknown option '" + std::string(arg) + "' (see exorehab --help)";
            return p;
        }
    }
    return p;
}

std::string invokedAs(const char* argv0) {
    if (isEmpty(argv0) || std::string_view(argv0).find('/') == std::string_view::npos) {
        return "exorehab";  // found on PATH: the installed copy
    }
    return argv0;
}

std::string missingDisplayMessage(const std::string& program) {
    const char* platform = std::getenv("QT_QPA_PLATFORM");
    const bool x11 = isEmpty(platform) || std::string_view(platform).starts_with("xcb");
    if (!x11) return {};  // offscreen, wayland, vnc...: Qt reports its own problems
    if (!isEmpty(std::getenv("DISPLAY")) || !isEmpty(std::getenv("WAYLAND_DISPLAY"))) return {};
    return "exorehab: no display available (DISPLAY is not set). Run it on a desktop, or "
           "headless with: xvfb-run " +
           program + "\n";
}

}  // namespace exo::gui
