#pragma once
// The command line of `exorehab`, read before Qt starts (so that --help and the
// "no display" message work without a display).
#include <optional>
#include <string>
#include <vector>

namespace exo::gui {

struct GuiOptions {
    bool help = false;
    std::string db;                           // empty: db::defaultDatabasePath(), the CLI's file
    std::string lang;                         // empty: the system locale
    std::string config;                       // empty: the built-in defaults
    std::vector<std::string> injections;      // --inject NAME@S, repeatable
    std::optional<double> idle_lock_minutes;  // none: the setting (default 15)
};

struct ParsedOptions {
    GuiOptions options;
    std::string error;  // not empty: what is wrong with the command line
};

ParsedOptions parseGuiOptions(int argc, char** argv);
std::string guiUsage();

// Empty when a display is there (or another platform was asked for with
// QT_QPA_PLATFORM); else the message for stderr.
std::string missingDisplayMessage();

}  // namespace exo::gui
