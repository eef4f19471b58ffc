#pragma once
// The risk file's own consistency, before any test is looked at: ids well formed and
// unique, every reference resolved, every hazard answered, every implemented control
// located in the code, every residual risk acceptable by the policy.
#include <filesystem>
#include <string>

#include "tools/safety/problem.h"
#include "tools/safety/safety_records.h"

namespace exo::safety {

// "RC-12" -> true for prefix "RC"; a positive number without leading zeros.
bool isIdOf(const std::string& id, const std::string& prefix);

// `root`: the repository, against which the controls' `where` paths are checked.
void checkSafetyFile(const SafetyFile& file, const std::filesystem::path& root, Problems& problems);

}  // namespace exo::safety
