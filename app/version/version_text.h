#pragma once
// What `--version` prints and the About box shows: "exorehab-cli 0.1.0 (commit 1a2b3c4d5e6f)",
// the version alone in a build without git.
#include <string>

namespace exo::build {

std::string versionNumber();  // "0.1.0"
std::string commitId();       // "1a2b3c4d5e6f", empty without git
std::string versionLine(const std::string& program);

}  // namespace exo::build
