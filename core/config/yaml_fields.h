#pragma once
// Small helpers to read YAML into typed fields with errors that say where (file, line,
// dotted key), what was found and what was expected. Unknown keys are errors: a typo
// in a clinical config must not silently fall back to a default.
#include <initializer_list>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/math/types.h"

namespace exo {

class ConfigError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

class YamlFields {
  public:
    explicit YamlFields(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;
    void requireMap(const YAML::Node& node, const std::string& key) const;
    void allowOnly(const YAML::Node& map, const std::string& key,
                   std::initializer_list<const char*> known) const;

    // Each reads map[name] into out when present, leaving out as it was when absent.
    void read(const YAML::Node& map, const std::string& key, const char* name, double& out) const;
    void read(const YAML::Node& map, const std::string& key, const char* name, int& out) const;
    void read(const YAML::Node& map, const std::string& key, const char* name, bool& out) const;
    void read(const YAML::Node& map, const std::string& key, const char* name,
              std::string& out) const;
    void read(const YAML::Node& map, const std::string& key, const char* name, Vec2& out) const;

    const std::string& source() const { return source_; }

  private:
    std::string source_;
};

// Loads a YAML file; throws ConfigError naming the file and line on syntax errors.
YAML::Node loadYamlFile(const std::string& path);
// The same, keeping the file's text (what was read is what was parsed).
YAML::Node loadYamlFile(const std::string& path, std::string& text);

}  // namespace exo
