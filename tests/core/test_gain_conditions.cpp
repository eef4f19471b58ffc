// The gain conditions (4) and (7) of seed 001 and the bounds M_m, M_M, C_M behind them.
#include <gtest/gtest.h>
#include <Eigen/SVD>

#include "core/control/gain_conditions.h"
#include "core/model/payload_arm_regressor.h"

namespace exo {
namespace {

ModelBounds paperBox() {
    const PayloadArmRegressor model;
    return modelBounds(model, ParamVector::Constant(1, 0.0), ParamVector::Constant(1, 2.0));
}

TEST(GainConditions, PayloadArmBoundsAreComparableToThePapers) {
    const ModelBounds b = paperBox();
    // The paper: M_M = 20, C_M = 5 for payloads 0..2 kg. M_M is the largest eigenvalue of
    // M(q2 = 0) with 2 kg: [17.79, 5.27; 5.27, 2.62].
    const Mat2 m_max = (Mat2() << 17.79, 5.27, 5.27, 2.62).finished();
    EXPECT_NEAR(b.M_M, singularValues(m_max)[0], 1e-9);
    EXPECT_GT(b.M_M, 18.0);
    EXPECT_LE(b.M_M, 20.0);
    EXPECT_GT(b.C_M, 3.5);
    EXPECT_LE(b.C_M, 5.0);
    EXPECT_GT(b.M_m, 0.3);
}

TEST(GainConditions, ThePapersBerghuisSettingsSatisfyFourAndSeven) {
    const GainVerdict v = checkGains(paperBox(), 0.5, Vec2::Constant(75.0), Vec2::Constant(40.0));
    EXPECT_TRUE(v.holds_4);
    EXPECT_NEAR(v.stiffness_bound, 4.0 * 75.0 / 80.0, 1e-12);
    EXPECT_GT(v.damping_bound, 0.5);
    EXPECT_TRUE(v.holds_7);
}

TEST(GainConditions, TooLargeALambdaOrTooSmallAKdFails) {
    const ModelBounds b = paperBox();
    EXPECT_FALSE(checkGains(b, 1.0, Vec2::Constant(75.0), Vec2::Constant(40.0)).holds_4);
    EXPECT_FALSE(checkGains(b, 0.5, Vec2::Constant(75.0), Vec2::Constant(20.0)).holds_4);
    // (7) is the tighter one with a small Kp.
    const GainVerdict soft = checkGains(b, 0.5, Vec2::Constant(20.0), Vec2::Constant(40.0));
    EXPECT_TRUE(soft.holds_4);
    EXPECT_FALSE(soft.holds_7);
}

TEST(GainConditions, ClosedFormSingularValuesMatchTheSvd) {
    for (int i = 0; i < 50; ++i) {
        const Mat2 a = Mat2::Random();
        const Eigen::JacobiSVD<Mat2> svd(a);
        const Vec2 s = singularValues(a);
        EXPECT_NEAR(s[0], svd.singularValues()[0], 1e-12);
        EXPECT_NEAR(s[1], svd.singularValues()[1], 1e-12);
    }
}

TEST(GainConditions, RefusesAnInvertedBox) {
    const PayloadArmRegressor model;
    EXPECT_THROW(modelBounds(model, ParamVector::Constant(1, 2.0), ParamVector::Constant(1, 0.0)),
                 std::invalid_argument);
}

}  // namespace
}  // namespace exo
