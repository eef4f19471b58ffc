#pragma once
// spdlog to the console and a rotating file (appDataDir()/logs/exorehab.log, 5 x 5 MB).
// The real-time thread never logs: its events reach the log through the event ring.
#include <string>

namespace exo {

// Returns the log file's path. Safe to call more than once.
std::string setUpLogging(bool verbose_console);

}  // namespace exo
