// The bus budget: the cycle's frames at their worst-case length against the bitrate and the
// TPDO wait, refused before the bus is opened.
#include <string>

#include <gtest/gtest.h>

#include "hal/canopen/bus_budget.h"
#include "hal/hardware_backend.h"

namespace exo::hal {
namespace {

DriveConfig drives(PdoLayout layout, int bitrate) {
    DriveConfig d = driveConfigFor(PlantParams{});
    d.pdo_layout = layout;
    d.bitrate = bitrate;
    return d;
}

// verifies: RC-53
TEST(BusBudget, TheCompactMappingFitsAtOneMegabit) {
    const BusBudget b = busBudget(drives(PdoLayout::Compact, 1000000), 0.001);
    EXPECT_EQ(b.tpdo_frames, 2);
    // SYNC 55 + 2 x (8-byte TPDO 135 + 2-byte RPDO1 75) + heartbeats 3 x 65 / 10.
    EXPECT_EQ(b.cycle_bits, 55 + 2 * (135 + 75) + 20);
    EXPECT_NEAR(b.cycle_share, 0.495, 1e-9);
    EXPECT_NEAR(b.tpdo_arrival_s, (55 + 2 * 135) * 1e-6 + 150e-6, 1e-12);
    EXPECT_TRUE(b.fits());
    EXPECT_NO_THROW(requireBusBudget(drives(PdoLayout::Compact, 1000000), 0.001));
}

// verifies: RC-53
TEST(BusBudget, TheClassicMappingIsRefusedNamingTheFiguresAndTheFix) {
    const BusBudget b = busBudget(drives(PdoLayout::Classic, 1000000), 0.001);
    EXPECT_EQ(b.tpdo_frames, 4);
    EXPECT_GT(b.cycle_share, 0.6);
    EXPECT_GT(b.tpdo_arrival_s, 0.0005);
    try {
        requireBusBudget(drives(PdoLayout::Classic, 1000000), 0.001);
        FAIL() << "classic at 1 Mbit/s was admitted";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("classic mapping at 1000 kbit/s"), std::string::npos) << what;
        EXPECT_NE(what.find("limit 60 %"), std::string::npos) << what;
        EXPECT_NE(what.find("pdo_mapping: compact"), std::string::npos) << what;
    }
}

// verifies: RC-53
TEST(BusBudget, HalfTheBitrateDoesNotFitEvenCompact) {
    const BusBudget b = busBudget(drives(PdoLayout::Compact, 500000), 0.001);
    EXPECT_GT(b.cycle_share, 0.9);
    EXPECT_FALSE(b.fits());
}

// verifies: RC-53
TEST(BusBudget, ARefusedMappingNeverOpensTheBus) {
    HardwareBackendOptions o;
    o.name = "can:exorehab-no-such-interface";
    o.drives = drives(PdoLayout::Classic, 1000000);
    PlantChoice plant;
    try {
        makeHardwareBackend(o, plant, 0.001, 1, Vec2::Zero());
        FAIL();
    } catch (const std::invalid_argument& e) {
        // The budget, not the missing interface: nothing was opened.
        EXPECT_NE(std::string(e.what()).find("does not fit the bus"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace exo::hal
