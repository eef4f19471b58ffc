#include "app/version/version_text.h"

#include "app/version/build_version.h"

namespace exo::build {

std::string versionNumber() { return kVersion; }

std::string commitId() { return kCommit; }

std::string versionLine(const std::string& program) {
    std::string line = program + " " + kVersion;
    if (*kCommit != '\0') line += std::string(" (commit ") + kCommit + ")";
    return line;
}

}  // namespace exo::build
