// A run's config is read once: what resolveRun read is what the session runs with and what
// its snapshot records, even when the file changes or disappears afterwards.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/config/yaml_fields.h"
#include "service_test_support.h"
#include "services/session/config_file.h"
#include "services/session/resource_paths.h"

namespace exo {
namespace {

namespace fs = std::filesystem;

fs::path tempFile(const std::string& name) {
    return fs::temp_directory_path() /
           ("exorehab-config-" + std::to_string(::getpid()) + "-" + name);
}

std::string fileText(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// verifies: RC-39
TEST(ConfigFile, ARunKeepsWhatItReadAfterTheFileIsGone) {
    const fs::path path = tempFile("once.yaml");
    const std::string text =
        "controller: {delta: 0.15}\nsession: {telemetry_capacity: 256, approach_speed: 0.1}\n";
    std::ofstream(path) << text;
    services::RunRequest request;
    request.subject = "s1";
    request.duration = 1.0;
    request.config_path = path.string();
    const services::ResolvedRun run = services::resolveRun(request);
    fs::remove(path);

    EXPECT_FALSE(run.config_file.built_in);
    EXPECT_EQ(run.config_file.path, path.string());
    EXPECT_EQ(run.config_file.text, text);
    EXPECT_EQ(run.config.nn_itsm.delta, 0.15);
    EXPECT_EQ(run.config_file.session.telemetry_capacity, 256u);
    EXPECT_EQ(run.config_file.session.approach.speed, 0.1);
    // The session and its snapshot take the config from the run, not from the file again.
    auto controller = makeController(run.config, run.plant);
    const services::SessionReport r = test::simulate(run, *controller);
    EXPECT_FALSE(r.aborted()) << r.end_reason;
    const std::string snapshot = services::configSnapshot(run, {});
    EXPECT_NE(snapshot.find("config_file: " + path.string()), std::string::npos) << snapshot;
    EXPECT_NE(snapshot.find("session: {telemetry_capacity: 256, approach_speed: 0.1}"),
              std::string::npos)
        << snapshot;
}

TEST(ConfigFile, TheDefaultsRecordTheShippedDefaultYaml) {
    const services::ConfigFile c = services::readConfigFile("");
    EXPECT_TRUE(c.built_in);
    // From this test's build tree: the build's copy, found from the executable.
    const fs::path defaults = services::resourceFile("config/default.yaml");
    ASSERT_FALSE(defaults.empty());
    EXPECT_EQ(c.path, defaults.string());
    EXPECT_EQ(c.text, fileText(defaults));
    EXPECT_NE(c.text.find("controller:"), std::string::npos);
    services::RunRequest request;
    const std::string snapshot = services::configSnapshot(services::resolveRun(request), {});
    EXPECT_NE(snapshot.find("config_file: " + defaults.string()), std::string::npos) << snapshot;
    EXPECT_EQ(snapshot.find("could not be found"), std::string::npos) << snapshot;
}

// verifies: RC-39
TEST(ConfigFile, AFileThatCannotBeReadOrParsedIsRefusedNamingIt) {
    const fs::path missing = tempFile("missing.yaml");
    try {
        services::readConfigFile(missing.string());
        ADD_FAILURE() << "a missing file was accepted";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot read '" + missing.string() + "'"),
                  std::string::npos)
            << e.what();
    }
    const fs::path bad = tempFile("bad.yaml");
    std::ofstream(bad) << "controller:\n  delta: [0.1\n";
    try {
        services::readConfigFile(bad.string());
        ADD_FAILURE() << "a syntax error was accepted";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find(bad.string() + ":"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
    }
    std::ofstream(bad) << "safety: {stall_warning: 0.5}\n";
    try {
        services::readConfigFile(bad.string());
        ADD_FAILURE() << "a safety section failing validation was accepted";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("stall_warning"), std::string::npos) << e.what();
    }
    fs::remove(bad);
}

}  // namespace
}  // namespace exo
