#include "tools/safety/safety_file_loader.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <functional>
#include <set>
#include <sstream>

namespace exo::safety {
namespace {

// Reads one mapping's keys, remembering which were read so the rest can be named unknown.
class EntryReader {
  public:
    EntryReader(const YAML::Node& node, std::string shown, Problems& problems)
        : node_(node), shown_(std::move(shown)), problems_(problems) {}

    SourceRef at() const { return {shown_, node_.Mark().line + 1}; }

    std::string text(const char* key, bool required = true) {
        const YAML::Node value = take(key, required);
        if (!value) return {};
        if (!value.IsScalar()) {
            complain(value, std::string("'") + key + "' must be text");
            return {};
        }
        return value.as<std::string>();
    }

    std::vector<std::string> list(const char* key, bool required = true) {
        const YAML::Node value = take(key, required);
        std::vector<std::string> out;
        if (!value) return out;
        if (value.IsScalar()) return {value.as<std::string>()};
        if (!value.IsSequence()) {
            complain(value, std::string("'") + key + "' must be a list");
            return out;
        }
        for (const auto& item : value) {
            if (item.IsScalar()) {
                out.push_back(item.as<std::string>());
            } else {
                complain(item, std::string("'") + key + "' must list text items");
            }
        }
        return out;
    }

    int level(const char* key) {
        const YAML::Node value = take(key, true);
        if (!value) return 0;
        int n = 0;
        if (!value.IsScalar() || !YAML::convert<int>::decode(value, n) || n < 1 || n > 5) {
            complain(value, std::string("'") + key + "' must be a level from 1 to 5");
            return 0;
        }
        return n;
    }

    bool flag(const char* key, bool fallback) {
        const YAML::Node value = take(key, false);
        if (!value) return fallback;
        bool b = fallback;
        if (!value.IsScalar() || !YAML::convert<bool>::decode(value, b)) {
            complain(value, std::string("'") + key + "' must be true or false");
        }
        return b;
    }

    // `status: implemented`, or `status: planned` with `issue: N`.
    Status status(int& issue) {
        const std::string s = text("status");
        const YAML::Node value = take("issue", false);
        if (value && (!value.IsScalar() || !YAML::convert<int>::decode(value, issue))) {
            complain(value, "'issue' must be an issue number");
        }
        if (s == "planned") {
            if (issue <= 0) complain(node_, "a planned entry names the issue that implements it");
            return Status::Planned;
        }
        if (s != "implemented" && !s.empty()) {
            complain(node_["status"], "'status' is 'implemented' or 'planned', not '" + s + "'");
        }
        return Status::Implemented;
    }

    // Call once every key was read.
    void finish() {
        for (const auto& pair : node_) {
            const std::string key = pair.first.as<std::string>();
            if (read_.count(key) == 0) complain(pair.first, "unknown key '" + key + "'");
        }
    }

  private:
    YAML::Node take(const char* key, bool required) {
        read_.insert(key);
        const YAML::Node value = node_[key];
        if (!value || value.IsNull()) {
            if (required) complain(node_, std::string("missing '") + key + "'");
            return YAML::Node(YAML::NodeType::Undefined);
        }
        return value;
    }

    void complain(const YAML::Node& where, const std::string& what) {
        problems_.push_back({shown_ + ":" + std::to_string(where.Mark().line + 1), what});
    }

    YAML::Node node_;
    std::string shown_;
    Problems& problems_;
    std::set<std::string> read_;
};

// The document's list under `key`, each entry given to `read`; other top-level keys are
// named unknown unless in `also`.
void forEachEntry(const std::string& text, const std::string& shown, const char* key,
                  const std::set<std::string>& also, Problems& problems,
                  const std::function<void(EntryReader&)>& read) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        problems.push_back({shown + ":" + std::to_string(e.mark.line + 1), e.msg});
        return;
    }
    if (!root.IsMap() || !root[key] || !root[key].IsSequence()) {
        problems.push_back({shown, std::string("expected a list under '") + key + "'"});
        return;
    }
    for (const auto& pair : root) {
        const std::string top = pair.first.as<std::string>();
        if (top != key && also.count(top) == 0) {
            problems.push_back({shown + ":" + std::to_string(pair.first.Mark().line + 1),
                                "unknown key '" + top + "'"});
        }
    }
    for (const auto& node : root[key]) {
        if (!node.IsMap()) {
            problems.push_back(
                {shown + ":" + std::to_string(node.Mark().line + 1), "an entry must be a map"});
            continue;
        }
        EntryReader entry(node, shown, problems);
        read(entry);
        entry.finish();
    }
}

std::string readText(const std::filesystem::path& path, Problems& problems) {
    std::ifstream in(path);
    if (!in) {
        problems.push_back({path.string(), "cannot be read"});
        return {};
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

void loadRequirements(const std::string& text, const std::string& shown, SafetyFile& file,
                      Problems& problems) {
    forEachEntry(text, shown, "requirements", {}, problems, [&](EntryReader& e) {
        Requirement r;
        r.at = e.at();
        r.id = e.text("id");
        r.title = e.text("title");
        r.text = e.text("text");
        r.safety = e.flag("safety", true);
        r.hazards = e.list("hazards", false);
        r.status = e.status(r.issue);
        file.requirements.push_back(std::move(r));
    });
}

void loadHazards(const std::string& text, const std::string& shown, SafetyFile& file,
                 Problems& problems) {
    forEachEntry(text, shown, "hazards", {}, problems, [&](EntryReader& e) {
        Hazard h;
        h.at = e.at();
        h.id = e.text("id");
        h.title = e.text("title");
        h.hazard = e.text("hazard");
        h.sequence = e.list("sequence");
        h.situation = e.text("situation");
        h.harm = e.text("harm");
        h.severity = e.level("severity");
        h.probability_before = e.level("probability_before");
        h.probability_after = e.level("probability_after");
        h.residual = e.text("residual", false);
        file.hazards.push_back(std::move(h));
    });
}

void loadControls(const std::string& text, const std::string& shown, SafetyFile& file,
                  Problems& problems) {
    forEachEntry(text, shown, "controls", {}, problems, [&](EntryReader& e) {
        RiskControl c;
        c.at = e.at();
        c.id = e.text("id");
        c.title = e.text("title");
        c.kind = e.text("kind");
        c.description = e.text("description");
        c.hazards = e.list("hazards");
        c.requirements = e.list("requirements", false);
        c.where = e.list("where", false);
        c.status = e.status(c.issue);
        file.controls.push_back(std::move(c));
    });
}

void loadExternal(const std::string& text, const std::string& shown, SafetyFile& file,
                  Problems& problems) {
    forEachEntry(text, shown, "external_controls", {}, problems, [&](EntryReader& e) {
        ExternalControl x;
        x.at = e.at();
        x.id = e.text("id");
        x.title = e.text("title");
        x.provided_by = e.text("provided_by");
        x.what = e.text("what");
        x.software_part = e.text("software_part", false);
        x.hazards = e.list("hazards");
        file.external.push_back(std::move(x));
    });
}

void loadUseErrors(const std::string& text, const std::string& shown, SafetyFile& file,
                   Problems& problems) {
    // `context`: the intended users, the use environment and the user interface's safety
    // parts, in words (IEC 62366-1 5.1 to 5.3), not checked.
    forEachEntry(text, shown, "use_errors", {"context"}, problems, [&](EntryReader& e) {
        UseError u;
        u.at = e.at();
        u.id = e.text("id");
        u.task = e.text("task");
        u.use_error = e.text("use_error");
        u.guard = e.text("guard");
        u.hazards = e.list("hazards");
        u.controls = e.list("controls");
        file.use_errors.push_back(std::move(u));
    });
}

void loadPolicy(const std::string& text, const std::string& shown, SafetyFile& file,
                Problems& problems) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        problems.push_back({shown + ":" + std::to_string(e.mark.line + 1), e.msg});
        return;
    }
    const auto fiveNames = [&](const char* key, std::array<std::string, 5>& out) {
        const YAML::Node list = root[key];
        if (!list || !list.IsSequence() || list.size() != 5) {
            problems.push_back({shown, std::string("'") + key + "' must list 5 levels, 1 first"});
            return;
        }
        for (std::size_t i = 0; i < 5; ++i) out[i] = list[i].as<std::string>();
    };
    fiveNames("severity", file.policy.severity);
    fiveNames("probability", file.policy.probability);
    const YAML::Node rows = root["acceptability"];
    if (!rows || !rows.IsSequence() || rows.size() != 5) {
        problems.push_back({shown, "'acceptability' must have 5 rows, severity 1 first"});
        return;
    }
    for (std::size_t s = 0; s < 5; ++s) {
        const std::string row = rows[s].as<std::string>();
        if (row.size() != 5 || row.find_first_not_of("ARU") != std::string::npos) {
            problems.push_back({shown + ":" + std::to_string(rows[s].Mark().line + 1),
                                "a row is 5 letters A, R or U (probability 1 first)"});
            continue;
        }
        for (std::size_t p = 0; p < 5; ++p) file.policy.acceptability[s][p] = row[p];
    }
}

SafetyFile loadSafetyFile(const std::filesystem::path& dir, const std::string& shown_dir,
                          Problems& problems) {
    SafetyFile file;
    const auto load = [&](const char* name, auto loader) {
        const std::string text = readText(dir / name, problems);
        if (!text.empty()) loader(text, shown_dir + "/" + name, file, problems);
    };
    load(kPolicyFile, loadPolicy);
    load(kRequirementsFile, loadRequirements);
    load(kHazardsFile, loadHazards);
    load(kControlsFile, loadControls);
    load(kExternalFile, loadExternal);
    load(kUsabilityFile, loadUseErrors);
    return file;
}

}  // namespace exo::safety
