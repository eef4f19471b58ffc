#include "core/config/yaml_fields.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace exo {
namespace {

std::string joinKey(const std::string& key, const char* name) {
    return key.empty() ? std::string(name) : key + "." + name;
}

std::string scalarText(const YAML::Node& node) {
    return node.IsScalar() ? node.Scalar() : std::string(node.IsSequence() ? "a list" : "a map");
}

}  // namespace

void YamlFields::fail(const YAML::Node& node, const std::string& message) const {
    const auto mark = node.Mark();
    if (mark.line >= 0) {
        throw ConfigError(fmt::format("{}:{}: {}", source_, mark.line + 1, message));
    }
    throw ConfigError(fmt::format("{}: {}", source_, message));
}

void YamlFields::requireMap(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) fail(node, fmt::format("'{}' must be a map of keys", key));
}

void YamlFields::allowOnly(const YAML::Node& map, const std::string& key,
                           std::initializer_list<const char*> known) const {
    requireMap(map, key);
    for (const auto& item : map) {
        const std::string name = item.first.as<std::string>();
        bool found = false;
        std::string list;
        for (const char* k : known) {
            found = found || name == k;
            list += list.empty() ? k : fmt::format(", {}", k);
        }
        if (!found) {
            fail(item.first, fmt::format("unknown key '{}' (known keys here: {})",
                                         joinKey(key, name.c_str()), list));
        }
    }
}

void YamlFields::read(const YAML::Node& map, const std::string& key, const char* name,
                      double& out) const {
    const YAML::Node node = map[name];
    if (!node) return;
    try {
        out = node.as<double>();
    } catch (const YAML::Exception&) {
        fail(node,
             fmt::format("'{}' must be a number (got '{}')", joinKey(key, name), scalarText(node)));
    }
}

void YamlFields::read(const YAML::Node& map, const std::string& key, const char* name,
                      int& out) const {
    const YAML::Node node = map[name];
    if (!node) return;
    try {
        out = node.as<int>();
    } catch (const YAML::Exception&) {
        fail(node, fmt::format("'{}' must be a whole number (got '{}')", joinKey(key, name),
                               scalarText(node)));
    }
}

void YamlFields::read(const YAML::Node& map, const std::string& key, const char* name,
                      bool& out) const {
    const YAML::Node node = map[name];
    if (!node) return;
    try {
        out = node.as<bool>();
    } catch (const YAML::Exception&) {
        fail(node, fmt::format("'{}' must be true or false (got '{}')", joinKey(key, name),
                               scalarText(node)));
    }
}

void YamlFields::read(const YAML::Node& map, const std::string& key, const char* name,
                      std::string& out) const {
    const YAML::Node node = map[name];
    if (!node) return;
    if (!node.IsScalar()) fail(node, fmt::format("'{}' must be text", joinKey(key, name)));
    out = node.Scalar();
}

void YamlFields::read(const YAML::Node& map, const std::string& key, const char* name,
                      Vec2& out) const {
    const YAML::Node node = map[name];
    if (!node) return;
    if (!node.IsSequence() || node.size() != kJoints) {
        fail(node, fmt::format("'{}' must be a list of {} numbers, one per joint (shoulder, "
                               "elbow), e.g. [1.0, 1.0]",
                               joinKey(key, name), kJoints));
    }
    for (int j = 0; j < kJoints; ++j) {
        try {
            out[j] = node[j].as<double>();
        } catch (const YAML::Exception&) {
            fail(node[j], fmt::format("'{}[{}]' must be a number (got '{}')", joinKey(key, name), j,
                                      scalarText(node[j])));
        }
    }
}

YAML::Node loadYamlFile(const std::string& path) {
    std::string text;
    return loadYamlFile(path, text);
}

YAML::Node loadYamlFile(const std::string& path, std::string& text) {
    std::ifstream in(path);
    if (!in) throw ConfigError(fmt::format("cannot read '{}': no such file or not readable", path));
    std::ostringstream out;
    out << in.rdbuf();
    text = out.str();
    try {
        return YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw ConfigError(
            fmt::format("{}:{}: YAML syntax error: {}", path, e.mark.line + 1, e.msg));
    }
}

}  // namespace exo
