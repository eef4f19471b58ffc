#include <fstream>

#include <gtest/gtest.h>

#include "core/config/yaml_fields.h"
#include "hal/epos2/drive_config.h"

namespace exo::hal {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

TEST(DriveConfig, TheShippedFileMatchesTheDefaultPlant) {
    const DriveConfig base = driveConfigFor(PlantParams{});
    DriveConfig other = base;
    other.joints[0].gear_ratio = 1.0;
    const DriveConfig loaded = loadDriveConfig(EXOREHAB_RESOURCE_DIR "/config/drives.yaml", other);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(loaded.joints[j].node_id, j + 1);
        EXPECT_EQ(loaded.joints[j].gear_ratio, base.joints[j].gear_ratio);
        EXPECT_EQ(loaded.joints[j].torquePerAmp(), PlantParams{}.actuators[j].torquePerAmp());
    }
    EXPECT_EQ(loaded.heartbeat_producer_ms, 10);
    EXPECT_EQ(loaded.heartbeat_consumer_timeout_ms, 30);
    EXPECT_EQ(loaded.master_node_id, 127);
    EXPECT_EQ(loaded.master_heartbeat_ms, 10);
    EXPECT_EQ(loaded.master_heartbeat_timeout_ms, 50);
}

// verifies: RC-21 RC-39
TEST(DriveConfig, TheMastersHeartbeatIsConfigurableAndChecked) {
    const DriveConfig base = driveConfigFor(PlantParams{});
    const DriveConfig c =
        loadDriveConfig(writeFile("hb.yaml",
                                  "drives:\n  master_node_id: 100\n  master_heartbeat_ms: 20\n"
                                  "  master_heartbeat_timeout_ms: 120\n"),
                        base);
    EXPECT_EQ(c.master_node_id, 100);
    EXPECT_EQ(c.master_heartbeat_ms, 20);
    EXPECT_EQ(c.master_heartbeat_timeout_ms, 120);
    try {
        loadDriveConfig(writeFile("hb2.yaml", "drives:\n  master_node_id: 1\n"), base);
        FAIL() << "the master took the shoulder drive's node id";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("drives.master_node_id must be 1..127 and differ "
                                             "from the drives' node ids 1 and 2 (got 1)"),
                  std::string::npos)
            << e.what();
    }
}

// verifies: RC-39
TEST(DriveConfig, UnknownKeysAreErrorsWithTheLine) {
    const std::string path =
        writeFile("drives_typo.yaml", "drives:\n  elbow:\n    node_id: 3\n    gear_raito: 2\n");
    try {
        loadDriveConfig(path, DriveConfig{});
        FAIL() << "accepted a typo";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find(":4: unknown key 'drives.elbow.gear_raito'"),
                  std::string::npos)
            << e.what();
    }
}

// verifies: RC-39
TEST(DriveConfig, InvalidValuesAreRefused) {
    EXPECT_THROW(
        loadDriveConfig(writeFile("d1.yaml", "drives:\n  elbow: {node_id: 1}\n"), DriveConfig{}),
        ConfigError);  // same node as the shoulder
    EXPECT_THROW(loadDriveConfig(writeFile("d2.yaml", "drives:\n  shoulder: {current_limit: 40}\n"),
                                 DriveConfig{}),
                 ConfigError);  // does not fit INT16 mA
    EXPECT_THROW(
        loadDriveConfig(writeFile("d3.yaml", "drives:\n  heartbeat_consumer_timeout_ms: 5\n"),
                        DriveConfig{}),
        ConfigError);
}

TEST(DriveConfig, UnitConversions) {
    DriveJointConfig d;
    d.gear_ratio = 100.0;
    d.encoder_counts_per_motor_rev = 2000.0;
    EXPECT_NEAR(d.countsPerRadian() * 2.0 * 3.141592653589793, 200000.0, 1e-6);
    EXPECT_NEAR(d.rpmPerRadPerSecond() * 2.0 * 3.141592653589793 / 60.0, 100.0, 1e-9);
}

}  // namespace
}  // namespace exo::hal
