#include "tools/safety/ctest_inventory.h"

#include <nlohmann/json.hpp>

#include <regex>
#include <sstream>

namespace exo::safety {
namespace {

std::string canonical(const std::string& path) {
    std::error_code ec;
    const auto p = std::filesystem::weakly_canonical(path, ec);
    return ec ? path : p.string();
}

}  // namespace

Inventory parseInventory(const std::string& ctest_json, const std::string& compile_commands,
                         Problems& problems) {
    Inventory inventory;
    try {
        const auto tests = nlohmann::json::parse(ctest_json).at("tests");
        for (const auto& t : tests) {
            CtestTest test;
            test.name = t.at("name").get<std::string>();
            if (t.contains("command")) {
                for (const auto& arg : t.at("command")) {
                    test.command.push_back(arg.get<std::string>());
                    test.canonical_command.push_back(canonical(test.command.back()));
                }
            }
            inventory.tests.push_back(std::move(test));
        }
    } catch (const nlohmann::json::exception& e) {
        problems.push_back({"ctest --show-only=json-v1", e.what()});
    }
    try {
        static const std::regex kTarget(R"(CMakeFiles/([^/]+)\.dir/)");
        for (const auto& entry : nlohmann::json::parse(compile_commands)) {
            const std::string file = entry.at("file").get<std::string>();
            const std::string output = entry.contains("output")
                                           ? entry.at("output").get<std::string>()
                                           : entry.at("command").get<std::string>();
            std::smatch m;
            if (std::regex_search(output, m, kTarget)) {
                inventory.targets_of_source[canonical(file)].insert(m[1]);
            }
        }
    } catch (const nlohmann::json::exception& e) {
        problems.push_back({"compile_commands.json", e.what()});
    }
    return inventory;
}

std::vector<const CtestTest*> runnersOf(const Inventory& inventory, const TaggedTest& test) {
    std::vector<const CtestTest*> runners;
    const std::string source = canonical(test.path.string());
    if (test.kind == TestKind::ShellCase) {
        for (const auto& t : inventory.tests) {
            bool script = false, the_case = false;
            for (std::size_t i = 0; i < t.command.size(); ++i) {
                if (!script && i < t.canonical_command.size() && t.canonical_command[i] == source) {
                    script = true;
                } else if (script && t.command[i] == test.name) {
                    the_case = true;
                }
            }
            if (script && the_case) runners.push_back(&t);
        }
        return runners;
    }
    const auto found = inventory.targets_of_source.find(source);
    if (found == inventory.targets_of_source.end()) return runners;
    for (const auto& t : inventory.tests) {
        for (const auto& arg : t.command) {
            if (found->second.count(std::filesystem::path(arg).filename().string()) != 0) {
                runners.push_back(&t);
                break;
            }
        }
    }
    return runners;
}

bool isGTestInstance(const std::string& ctest_name, const std::string& suite_dot_name) {
    const auto dot = suite_dot_name.find('.');
    const std::string suite = suite_dot_name.substr(0, dot);
    const std::string name = suite_dot_name.substr(dot + 1);
    // [Prefix/]Suite[/Type].Name[/param], or a typed test as gtest_discover_tests names it:
    // Suite.Name<Suite/Type.  # TypeParam = ...>
    const auto split = ctest_name.find('.');
    if (split == std::string::npos) return false;
    const std::string right = ctest_name.substr(split + 1);
    if (right != name && right.rfind(name + "/", 0) != 0 && right.rfind(name + "<", 0) != 0) {
        return false;
    }
    std::vector<std::string> parts;
    std::istringstream left(ctest_name.substr(0, split));
    for (std::string part; std::getline(left, part, '/');) parts.push_back(part);
    switch (parts.size()) {
        case 1:
            return parts[0] == suite;
        case 2:
            return parts[0] == suite || parts[1] == suite;
        case 3:
            return parts[1] == suite;
        default:
            return false;
    }
}

}  // namespace exo::safety
