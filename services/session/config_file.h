#pragma once
// A run's config, read once: the file's text (what a recorded session keeps in its
// snapshot) and what it parses to (the controller and plant, the session and safety
// sections). Every run, recorded or not, takes its config from here.
#include <string>

#include "core/config/run_config.h"
#include "core/runtime/session_params.h"

namespace exo::services {

struct ConfigFile {
    // No --config: the built-in defaults; `path` and `text` are then the shipped
    // config/default.yaml (the same values, for the record), empty when it cannot be found.
    bool built_in = true;
    std::string path;
    std::string text;
    RunConfig run;
    // The "session" and "safety" sections, period from `run`; the range of motion is the
    // plant's until the session narrows it to the subject's.
    SessionParams session;
};

// `path` empty: the built-in defaults. Throws ConfigError naming the file and what is wrong.
ConfigFile readConfigFile(const std::string& path);
// The same from a config's text (a recorded session's snapshot); `source` names it in errors.
ConfigFile configFromText(const std::string& text, const std::string& source);

}  // namespace exo::services
