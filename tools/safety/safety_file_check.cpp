#include "tools/safety/safety_file_check.h"

#include <map>
#include <set>

namespace exo::safety {
namespace {

// Ids of one kind: each well formed and used once.
template <class Entry>
std::set<std::string> collectIds(const std::vector<Entry>& entries, const std::string& prefix,
                                 Problems& problems) {
    std::set<std::string> ids;
    for (const auto& e : entries) {
        if (!isIdOf(e.id, prefix)) {
            problems.push_back({e.at.text(), "'" + e.id + "' is not an id " + prefix + "-n"});
        } else if (!ids.insert(e.id).second) {
            problems.push_back({e.at.text(), e.id + " is used twice"});
        }
    }
    return ids;
}

void checkRefs(const SourceRef& at, const std::string& owner, const std::vector<std::string>& refs,
               const std::set<std::string>& known, const char* what, Problems& problems) {
    for (const auto& ref : refs) {
        if (known.count(ref) == 0) {
            problems.push_back({at.text(), owner + " names " + ref + ", which is no " + what});
        }
    }
}

}  // namespace

bool isIdOf(const std::string& id, const std::string& prefix) {
    if (id.size() < prefix.size() + 2 || id.compare(0, prefix.size(), prefix) != 0 ||
        id[prefix.size()] != '-') {
        return false;
    }
    const std::string number = id.substr(prefix.size() + 1);
    return number[0] != '0' && number.find_first_not_of("0123456789") == std::string::npos;
}

void checkSafetyFile(const SafetyFile& file, const std::filesystem::path& root,
                     Problems& problems) {
    const auto requirements = collectIds(file.requirements, "REQ", problems);
    const auto hazards = collectIds(file.hazards, "HAZ", problems);
    const auto controls = collectIds(file.controls, "RC", problems);
    collectIds(file.external, "EXT", problems);
    collectIds(file.use_errors, "UE", problems);

    std::map<std::string, int> answers;  // hazard -> controls (software or not) naming it
    for (const auto& r : file.requirements) {
        checkRefs(r.at, r.id, r.hazards, hazards, "hazard", problems);
    }
    for (const auto& c : file.controls) {
        checkRefs(c.at, c.id, c.hazards, hazards, "hazard", problems);
        checkRefs(c.at, c.id, c.requirements, requirements, "requirement", problems);
        if (c.hazards.empty()) problems.push_back({c.at.text(), c.id + " answers no hazard"});
        for (const auto& h : c.hazards) ++answers[h];
        if (c.status == Status::Planned) continue;  // its files may not exist yet
        if (c.where.empty()) {
            problems.push_back({c.at.text(), c.id + " is implemented but says nowhere where"});
        }
        for (const auto& path : c.where) {
            if (!std::filesystem::exists(root / path)) {
                problems.push_back({c.at.text(), c.id + " names '" + path + "', not in the tree"});
            }
        }
    }
    for (const auto& x : file.external) {
        checkRefs(x.at, x.id, x.hazards, hazards, "hazard", problems);
        for (const auto& h : x.hazards) ++answers[h];
        static const std::set<std::string> kProviders = {"drives", "mechanics", "electrical",
                                                         "clinic"};
        if (kProviders.count(x.provided_by) == 0) {
            problems.push_back({x.at.text(), x.id + ": provided_by is drives, mechanics, "
                                                    "electrical or clinic"});
        }
    }
    for (const auto& u : file.use_errors) {
        checkRefs(u.at, u.id, u.hazards, hazards, "hazard", problems);
        checkRefs(u.at, u.id, u.controls, controls, "risk control", problems);
    }
    for (const auto& h : file.hazards) {
        if (answers[h.id] == 0) {
            problems.push_back({h.at.text(), h.id + " has no risk control (RC or EXT)"});
        }
        if (h.severity == 0 || h.probability_before == 0 || h.probability_after == 0) continue;
        if (h.probability_after > h.probability_before) {
            problems.push_back({h.at.text(), h.id + ": the controls make the harm more likely"});
        }
        if (file.policy.severity[0].empty()) continue;  // no policy read: said already
        const char after = file.policy.judge(h.severity, h.probability_after);
        if (after == 'U') {
            problems.push_back({h.at.text(), h.id + ": the residual risk is unacceptable"});
        } else if (after == 'R' && h.residual.empty()) {
            problems.push_back({h.at.text(), h.id + ": a residual risk to reduce as far as "
                                                    "possible needs its 'residual' argument"});
        }
    }
}

}  // namespace exo::safety
