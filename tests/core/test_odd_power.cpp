#include <cmath>

#include <gtest/gtest.h>

#include "core/math/odd_power.h"

namespace exo {

TEST(OddPower, NegativeBaseGivesTheRealOddRoot) {
    // std::pow(-0.5, 5/9) is NaN; the paper's x^gamma is the real root.
    EXPECT_TRUE(std::isnan(std::pow(-0.5, 5.0 / 9.0)));
    EXPECT_DOUBLE_EQ(oddPower(-0.5, 5.0 / 9.0), -std::pow(0.5, 5.0 / 9.0));
    EXPECT_DOUBLE_EQ(oddPower(-8.0, 1.0 / 3.0), -2.0);
}

TEST(OddPower, IsOddAndKeepsSign) {
    for (double x : {1e-9, 0.01, 0.3, 1.0, 7.5}) {
        for (double g : {5.0 / 9.0, 5.0 / 7.0, 1.0}) {
            EXPECT_DOUBLE_EQ(oddPower(-x, g), -oddPower(x, g));
            EXPECT_GT(oddPower(x, g), 0.0);
        }
    }
    EXPECT_EQ(oddPower(0.0, 5.0 / 9.0), 0.0);
    EXPECT_EQ(oddPower(-0.0, 5.0 / 9.0), 0.0);
}

TEST(OddPower, VectorFormIsElementwise) {
    const Vec2 v = oddPower(Vec2(-0.25, 0.04), 0.5);
    EXPECT_DOUBLE_EQ(v[0], -0.5);
    EXPECT_DOUBLE_EQ(v[1], 0.2);
}

}  // namespace exo
