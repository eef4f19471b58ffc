#pragma once
// The risk file (docs/safety/*.yaml) as data: requirements, hazards, risk controls, the
// controls outside the software, the use errors, and the policy that judges a risk.
#include <array>
#include <string>
#include <vector>

namespace exo::safety {

// Where an entry or a tag was read, for messages ("docs/safety/hazards.yaml:12").
struct SourceRef {
    std::string file;
    int line = 0;
    std::string text() const { return file + ":" + std::to_string(line); }
};

// A control or requirement is implemented (it needs a test that passed in this run) or
// planned by an open issue (no test needed yet).
enum class Status { Implemented, Planned };

struct Requirement {
    std::string id;
    std::string title;
    std::string text;
    bool safety = true;
    Status status = Status::Implemented;
    int issue = 0;  // the issue that implements it, when planned
    std::vector<std::string> hazards;
    SourceRef at;
};

struct Hazard {
    std::string id;
    std::string title;
    std::string hazard;                 // the source of harm
    std::vector<std::string> sequence;  // sequences of events that lead to the situation
    std::string situation;              // the hazardous situation
    std::string harm;
    int severity = 0;            // 1..5, the policy's scale
    int probability_before = 0;  // of the harm, software failure taken as certain
    int probability_after = 0;   // with every control listed for the hazard
    std::string residual;        // why what is left is acceptable
    SourceRef at;
};

struct RiskControl {
    std::string id;
    std::string title;
    std::string kind;  // ISO 14971 7.1: by design, protective measure, information for safety
    std::string description;
    std::vector<std::string> hazards;
    std::vector<std::string> requirements;
    std::vector<std::string> where;  // files or folders of the repository
    Status status = Status::Implemented;
    int issue = 0;
    SourceRef at;
};

// A control the software does not provide: the drives, the mechanics, the clinic.
struct ExternalControl {
    std::string id;
    std::string title;
    std::string provided_by;  // drives, mechanics, electrical, clinic
    std::string what;
    std::string software_part;  // what the software does about it, if anything
    std::vector<std::string> hazards;
    SourceRef at;
};

// IEC 62366-1: a use error the user interface guards against, and the controls that do.
struct UseError {
    std::string id;
    std::string task;
    std::string use_error;
    std::string guard;  // the user interface's answer, in words
    std::vector<std::string> hazards;
    std::vector<std::string> controls;
    SourceRef at;
};

// Acceptability of a risk: 'A' acceptable, 'R' acceptable once reduced as far as possible
// (the residual is argued), 'U' unacceptable. Indexed [severity - 1][probability - 1].
struct RiskPolicy {
    std::array<std::string, 5> severity;
    std::array<std::string, 5> probability;
    std::array<std::array<char, 5>, 5> acceptability{};
    char judge(int severity_level, int probability_level) const {
        return acceptability[severity_level - 1][probability_level - 1];
    }
};

struct SafetyFile {
    std::vector<Requirement> requirements;
    std::vector<Hazard> hazards;
    std::vector<RiskControl> controls;
    std::vector<ExternalControl> external;
    std::vector<UseError> use_errors;
    RiskPolicy policy;
};

}  // namespace exo::safety
