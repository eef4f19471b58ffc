#include <stdexcept>

#include <gtest/gtest.h>

#include "core/model/body_segments.h"
#include "core/model/plant_params.h"

namespace exo {

TEST(BodySegments, WintersTableForSubjectTwo) {
    const ArmSegments arm = armSegmentsFromAnthropometry({95.0, 1.88});
    EXPECT_NEAR(arm.upper_arm.mass, 0.028 * 95.0, 1e-12);
    EXPECT_NEAR(arm.upper_arm.length, 0.186 * 1.88, 1e-12);
    EXPECT_NEAR(arm.upper_arm.com, 0.436 * 0.186 * 1.88, 1e-12);
    const double r1 = 0.322 * 0.186 * 1.88;
    EXPECT_NEAR(arm.upper_arm.inertia_com, 0.028 * 95.0 * r1 * r1, 1e-12);
    EXPECT_NEAR(arm.forearm_hand.mass, 0.022 * 95.0, 1e-12);
    EXPECT_NEAR(arm.forearm_hand.com, 0.682 * 0.146 * 1.88, 1e-12);
}

// verifies: RC-40
TEST(BodySegments, RefusesImplausibleBodies) {
    EXPECT_THROW(armSegmentsFromAnthropometry({5.0, 1.7}), std::invalid_argument);
    EXPECT_THROW(armSegmentsFromAnthropometry({70.0, 3.0}), std::invalid_argument);
}

TEST(SubjectPresets, ParsesPresetsAndMassHeight) {
    EXPECT_FALSE(parseSubject("exo").body.has_value());
    EXPECT_DOUBLE_EQ(parseSubject("s1").body->body_mass, 72.0);
    EXPECT_DOUBLE_EQ(parseSubject("s2").body->height, 1.88);
    const auto custom = parseSubject("80:1.75");
    EXPECT_DOUBLE_EQ(custom.body->body_mass, 80.0);
    EXPECT_DOUBLE_EQ(custom.body->height, 1.75);
}

TEST(SubjectPresets, BadTextNamesTheAcceptedForms) {
    try {
        parseSubject("s3");
        FAIL() << "s3 accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("MASS:HEIGHT"), std::string::npos);
    }
    EXPECT_THROW(parseSubject("80:tall"), std::invalid_argument);
    EXPECT_THROW(parseSubject("80:4.0"), std::invalid_argument);  // out of range
}

}  // namespace exo
