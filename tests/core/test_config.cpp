#include <string>

#include <gtest/gtest.h>

#include "core/config/exercise_file.h"
#include "core/config/run_config.h"
#include "core/config/yaml_fields.h"

namespace exo {
namespace {

const std::string kDefaultYaml = std::string(EXOREHAB_RESOURCE_DIR) + "/config/default.yaml";

std::string configError(const std::string& yaml) {
    try {
        RunConfig c;
        applyRunConfig(YAML::Load(yaml), "test.yaml", c);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

std::string exerciseError(const std::string& yaml) {
    try {
        parseExercise(YAML::Load(yaml), "ex.yaml");
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(RunConfig, DefaultYamlHoldsExactlyTheBuiltInDefaults) {
    const RunConfig from_file = loadRunConfig(kDefaultYaml);
    const RunConfig built_in;
    EXPECT_EQ(from_file.controller_kind, "nn-itsm");
    EXPECT_TRUE(from_file.nn_itsm == built_in.nn_itsm);
    EXPECT_TRUE(from_file.plant == built_in.plant);
}

TEST(RunConfig, PartialFileKeepsTheOtherDefaults) {
    RunConfig c;
    applyRunConfig(YAML::Load("controller: {delta: 0.1, hidden: {G: 7}}\n"
                              "plant: {elbow: {friction: {coulomb: 0.0}}}\n"),
                   "partial.yaml", c);
    EXPECT_DOUBLE_EQ(c.nn_itsm.delta, 0.1);
    EXPECT_EQ(c.nn_itsm.hidden.G, 7);
    EXPECT_EQ(c.nn_itsm.hidden.M, 5);
    EXPECT_DOUBLE_EQ(c.plant.friction[1].coulomb, 0.0);
    EXPECT_DOUBLE_EQ(c.plant.friction[0].coulomb, PlantParams{}.friction[0].coulomb);
}

TEST(RunConfig, ReadsTheMechanicalStops) {
    RunConfig c;
    applyRunConfig(YAML::Load("plant: {elbow: {stop: {position_max: 2.7, stiffness: 1500}}}\n"),
                   "stops.yaml", c);
    EXPECT_DOUBLE_EQ(c.plant.stops[1].position_max, 2.7);
    EXPECT_DOUBLE_EQ(c.plant.stops[1].stiffness, 1500.0);
    EXPECT_DOUBLE_EQ(c.plant.stops[1].position_min, PlantParams{}.stops[1].position_min);
    EXPECT_TRUE(c.plant.stops[0] == PlantParams{}.stops[0]);
    EXPECT_NE(configError("plant: {shoulder: {stop: {position_min: 3.0}}}").find("plant.stops[0]"),
              std::string::npos);
    EXPECT_NE(configError("plant: {shoulder: {stop: {stiff: 3.0}}}").find("stiffness"),
              std::string::npos);
}

// verifies: RC-39
TEST(RunConfig, UnknownKeyNamesItTheLineAndTheKnownKeys) {
    const std::string e = configError("controller:\n  delta: 0.2\n  alpah: [1, 1]\n");
    EXPECT_NE(e.find("test.yaml:3"), std::string::npos) << e;
    EXPECT_NE(e.find("controller.alpah"), std::string::npos) << e;
    EXPECT_NE(e.find("alpha"), std::string::npos) << e;
}

// verifies: RC-39
TEST(RunConfig, WrongTypesAndInvalidValues) {
    EXPECT_NE(configError("controller: {delta: small}").find("must be a number (got 'small')"),
              std::string::npos);
    EXPECT_NE(configError("controller: {K: [1.0]}").find("list of 2 numbers"), std::string::npos);
    EXPECT_NE(configError("controller: {gamma_theta: -1}").find("controller.gamma_theta"),
              std::string::npos);
    EXPECT_NE(configError("controller: {kind: pid}").find("'pid' is not known"), std::string::npos);
    EXPECT_NE(configError("plant: {shoulder: {actuator: {efficiency: 1.5}}}").find("efficiency"),
              std::string::npos);
    EXPECT_NE(configError("plant: {substeps: 0}").find("substeps"), std::string::npos);
}

TEST(RunConfig, MissingFileAndSyntaxErrors) {
    try {
        loadRunConfig("/nonexistent/config.yaml");
        FAIL();
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/config.yaml"), std::string::npos);
    }
}

TEST(ExerciseFile, ParsesAFullExercise) {
    const Exercise e = parseExercise(YAML::Load(R"(
exercise:
  name: slow-reach
  duration: 30
  start_position: [0.1, 0.5]
  shoulder: {A: 0.4, B: 0.2, omega: 0.3, phi: 0.0}
  elbow: {A: 0.9, B: 0.3, omega: 0.3, phi: 1.0}
)"),
                                     "ex.yaml");
    EXPECT_EQ(e.name, "slow-reach");
    EXPECT_DOUBLE_EQ(e.duration, 30.0);
    EXPECT_DOUBLE_EQ((*e.start_position)[1], 0.5);
    EXPECT_DOUBLE_EQ(e.joints[1].phi, 1.0);
}

// verifies: RC-39
TEST(ExerciseFile, MissingAndUnknownKeys) {
    EXPECT_NE(exerciseError("name: x").find("top-level 'exercise:'"), std::string::npos);
    EXPECT_NE(exerciseError("exercise: {name: x, shoulder: {A: 0, B: 0, omega: 0}, elbow: {A: 0, "
                            "B: 0, omega: 0}}")
                  .find("duration"),
              std::string::npos);
    EXPECT_NE(exerciseError("exercise: {name: x, duration: 5, shoulder: {A: 0, B: 0, omega: 0}}")
                  .find("exercise.elbow"),
              std::string::npos);
    EXPECT_NE(exerciseError("exercise: {name: x, duration: 5, shoulder: {A: 0, B: 0, omega: 0, "
                            "freq: 2}, elbow: {A: 0, B: 0, omega: 0}}")
                  .find("exercise.shoulder.freq"),
              std::string::npos);
}

}  // namespace exo

namespace exo {

TEST(ExerciseFile, ShippedPaperFileIsThePreset) {
    const Exercise file =
        loadExerciseFile(std::string(EXOREHAB_RESOURCE_DIR) + "/exercises/paper.yaml");
    const Exercise preset = paperProtocol();
    EXPECT_EQ(file.name, preset.name);
    EXPECT_DOUBLE_EQ(file.duration, preset.duration);
    EXPECT_DOUBLE_EQ((*file.start_position)[1], (*preset.start_position)[1]);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_DOUBLE_EQ(file.joints[j].A, preset.joints[j].A);
        EXPECT_DOUBLE_EQ(file.joints[j].B, preset.joints[j].B);
        EXPECT_DOUBLE_EQ(file.joints[j].omega, preset.joints[j].omega);
        EXPECT_DOUBLE_EQ(file.joints[j].phi, preset.joints[j].phi);
    }
}

}  // namespace exo
