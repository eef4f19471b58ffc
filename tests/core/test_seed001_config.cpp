// The seed-001 controllers' sections of the run configuration.
#include <string>

#include <gtest/gtest.h>

#include "core/config/run_config.h"
#include "core/config/yaml_fields.h"

namespace exo {
namespace {

std::string configError(const std::string& yaml) {
    try {
        RunConfig c;
        applyRunConfig(YAML::Load(yaml), "test.yaml", c);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

TEST(Seed001Config, DefaultYamlHoldsTheBuiltInSeed001Defaults) {
    const RunConfig f = loadRunConfig(std::string(EXOREHAB_RESOURCE_DIR) + "/config/default.yaml");
    const RunConfig built_in;
    EXPECT_TRUE(f.berghuis == built_in.berghuis);
    EXPECT_TRUE(f.berghuis_known == built_in.berghuis_known);
    EXPECT_TRUE(f.slotine_li == built_in.slotine_li);
    EXPECT_TRUE(f.pd == built_in.pd);
}

TEST(Seed001Config, EachKindReadsItsOwnSection) {
    RunConfig c;
    applyRunConfig(YAML::Load("controller:\n  kind: slotine-li\n"
                              "  slotine-li: {kd: [30, 20], initial_estimate: zero}\n"
                              "  pd: {gravity_model: device}\n"),
                   "t.yaml", c);
    EXPECT_EQ(c.controller_kind, "slotine-li");
    EXPECT_DOUBLE_EQ(c.slotine_li.kd[1], 20.0);
    EXPECT_DOUBLE_EQ(c.slotine_li.lambda0, 1.0);
    EXPECT_EQ(c.slotine_li.initial_estimate, ModelEstimate::Zero);
    EXPECT_EQ(c.pd.gravity_model, ModelEstimate::Device);
}

// verifies: RC-39
TEST(Seed001Config, UnknownKeysAndBadValuesAreErrors) {
    EXPECT_NE(configError("controller: {berghuis: {kp: [1, 1], kpp: 2}}")
                  .find("unknown key 'controller.berghuis.kpp'"),
              std::string::npos);
    // The known-parameter law has no adaptation gain.
    EXPECT_NE(configError("controller: {berghuis-known: {gamma: 2}}")
                  .find("controller.berghuis-known.gamma"),
              std::string::npos);
    EXPECT_NE(configError("controller: {slotine-li: {lambda0: -1}}")
                  .find("controller.slotine-li.lambda0 must be a positive number"),
              std::string::npos);
    EXPECT_NE(configError("controller: {pd: {gravity_model: guess}}").find("'guess'"),
              std::string::npos);
    EXPECT_NE(configError("controller: {kind: pid}").find("berghuis-known"), std::string::npos);
}

}  // namespace
}  // namespace exo
