#include "services/session/config_file.h"

#include "core/config/session_config.h"
#include "core/config/yaml_fields.h"
#include "services/session/resource_paths.h"

namespace exo::services {
namespace {

void applyConfig(const YAML::Node& root, const std::string& source, ConfigFile& c) {
    applyRunConfig(root, source, c.run);
    c.session.period = c.run.period;
    c.session.safety.range_of_motion = c.run.plant.limits;
    applySessionConfig(root, source, c.session);
}

}  // namespace

ConfigFile readConfigFile(const std::string& path) {
    ConfigFile c;
    c.session.period = c.run.period;
    c.session.safety.range_of_motion = c.run.plant.limits;
    if (path.empty()) {
        c.path = resourceFile("config/default.yaml").string();
        // Only its text is kept: the values are the built-in ones (test_config checks they agree).
        // Unreadable or missing, the snapshot says so.
        try {
            if (!c.path.empty()) loadYamlFile(c.path, c.text);
        } catch (const ConfigError&) {
        }
        return c;
    }
    c.built_in = false;
    c.path = path;
    const YAML::Node root = loadYamlFile(path, c.text);
    applyConfig(root, path, c);
    return c;
}

ConfigFile configFromText(const std::string& text, const std::string& source) {
    ConfigFile c;
    c.built_in = false;
    c.path = source;
    c.text = text;
    try {
        applyConfig(YAML::Load(text), source, c);
    } catch (const YAML::Exception& e) {
        throw ConfigError(source + ": " + e.what());
    }
    return c;
}

}  // namespace exo::services
