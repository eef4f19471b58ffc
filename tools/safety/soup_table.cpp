#include "tools/safety/soup_table.h"

#include <yaml-cpp/yaml.h>

#include <set>

namespace exo::safety {

std::vector<SoupItem> loadSoupTable(const std::string& text, const std::string& shown,
                                    Problems& problems) {
    std::vector<SoupItem> items;
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        problems.push_back({shown + ":" + std::to_string(e.mark.line + 1), e.msg});
        return items;
    }
    if (!root.IsMap() || !root["soup"] || !root["soup"].IsSequence()) {
        problems.push_back({shown, "expected a list under 'soup'"});
        return items;
    }
    static const std::set<std::string> kKeys = {"name",    "kind",      "packages", "purpose",
                                                "trusted", "relied_on", "anomalies"};
    static const std::set<std::string> kKinds = {"library", "header-only", "platform", "test-tool"};
    std::set<std::string> names, packages;
    for (const auto& node : root["soup"]) {
        SoupItem item;
        const std::string where = shown + ":" + std::to_string(node.Mark().line + 1);
        item.at = {shown, node.Mark().line + 1};
        for (const auto& pair : node) {
            const std::string key = pair.first.as<std::string>();
            if (kKeys.count(key) == 0) problems.push_back({where, "unknown key '" + key + "'"});
        }
        const auto text_of = [&](const char* key) {
            const YAML::Node v = node[key];
            if (!v || !v.IsScalar() || v.as<std::string>().empty()) {
                problems.push_back({where, std::string("missing '") + key + "'"});
                return std::string();
            }
            return v.as<std::string>();
        };
        item.name = text_of("name");
        item.kind = text_of("kind");
        item.purpose = text_of("purpose");
        item.trusted = text_of("trusted");
        item.relied_on = text_of("relied_on");
        item.anomalies = text_of("anomalies");
        if (!item.kind.empty() && kKinds.count(item.kind) == 0) {
            problems.push_back({where, "kind is library, header-only, platform or test-tool"});
        }
        const YAML::Node list = node["packages"];
        if (!list || !list.IsSequence() || list.size() == 0) {
            problems.push_back({where, "'packages' lists its Debian packages"});
        } else {
            for (const auto& p : list) {
                item.packages.push_back(p.as<std::string>());
                if (!packages.insert(item.packages.back()).second) {
                    problems.push_back(
                        {where, "package " + item.packages.back() + " is in two entries"});
                }
            }
        }
        if (!item.name.empty() && !names.insert(item.name).second) {
            problems.push_back({where, item.name + " is listed twice"});
        }
        items.push_back(std::move(item));
    }
    return items;
}

}  // namespace exo::safety
