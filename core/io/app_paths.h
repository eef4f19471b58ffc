#pragma once
// Where the application keeps its data: $XDG_DATA_HOME/exorehab, or
// ~/.local/share/exorehab (the platform's application-data folder on Linux).
#include <string>

namespace exo {

// Created on first use, owner only (0700: it holds health data); throws std::runtime_error naming
// the folder when it cannot be.
std::string appDataDir();

}  // namespace exo
