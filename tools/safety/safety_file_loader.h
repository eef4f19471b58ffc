#pragma once
// Reads the risk file's YAML documents. Every entry's keys are checked: a missing required
// key, an unknown key or a value of the wrong type is a problem naming the file and line,
// so that a typo cannot drop a hazard or a control from the check.
#include <filesystem>
#include <string>

#include "tools/safety/problem.h"
#include "tools/safety/safety_records.h"

namespace exo::safety {

// The documents of docs/safety/, by file name.
inline constexpr const char* kRequirementsFile = "requirements.yaml";
inline constexpr const char* kHazardsFile = "hazards.yaml";
inline constexpr const char* kControlsFile = "risk-controls.yaml";
inline constexpr const char* kExternalFile = "device-limits.yaml";
inline constexpr const char* kUsabilityFile = "usability.yaml";
inline constexpr const char* kPolicyFile = "risk-policy.yaml";

// One document's text into `file`; `shown` is its name in messages.
void loadRequirements(const std::string& text, const std::string& shown, SafetyFile& file,
                      Problems& problems);
void loadHazards(const std::string& text, const std::string& shown, SafetyFile& file,
                 Problems& problems);
void loadControls(const std::string& text, const std::string& shown, SafetyFile& file,
                  Problems& problems);
void loadExternal(const std::string& text, const std::string& shown, SafetyFile& file,
                  Problems& problems);
void loadUseErrors(const std::string& text, const std::string& shown, SafetyFile& file,
                   Problems& problems);
void loadPolicy(const std::string& text, const std::string& shown, SafetyFile& file,
                Problems& problems);

// Every document of `dir`; `shown_dir` prefixes the file names in messages.
SafetyFile loadSafetyFile(const std::filesystem::path& dir, const std::string& shown_dir,
                          Problems& problems);

}  // namespace exo::safety
