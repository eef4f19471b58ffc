#pragma once
// The command line of `exorehab`, read before Qt starts (so that --help and the
// "no display" message work without a display).
#include <optional>
#include <string>
#include <vector>

namespace exo::gui {

struct GuiOptions {
    bool help = false;
    bool version = false;
    std::string db;                           // empty: db::defaultDatabasePath(), the CLI's file
    std::string lang;                         // empty: the system locale
    std::string config;                       // empty: the built-in defaults
    std::string station;                      // empty: the setting station.name, else the host
    std::vector<std::string> injections;      // --inject NAME@S, repeatable
    std::optional<double> idle_lock_minutes;  // none: the setting (default 15)
};

struct ParsedOptions {
    GuiOptions options;
    std::string error;  // not empty: what is wrong with the command line
};

ParsedOptions parseGuiOptions(int argc, char** argv);
// `program` is how the user ran it (argv[0]): the hints repeat it, so an installed copy reads
// "xvfb-run exorehab" and a build tree's "xvfb-run ./build/app/gui/exorehab".
std::string guiUsage(const std::string& program = "exorehab");

// Empty when a display is there (or another platform was asked for with
// QT_QPA_PLATFORM); else the message for stderr.
std::string missingDisplayMessage(const std::string& program = "exorehab");

// How to run `argv0` again from a shell: its path when it was run by one, else "exorehab".
std::string invokedAs(const char* argv0);

}  // namespace exo::gui
