#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "nn_itsm_test_support.h"

namespace exo {
namespace {

std::string loadError(NnItsmController& c, std::span<const std::uint8_t> blob) {
    try {
        c.loadLearnedState(blob);
    } catch (const LearnedStateError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(LearnedState, RoundTripIsBitExact) {
    NnItsmController a(NnItsmParams{});
    test::loadRandomState(a, 21, 3.0);
    // Learn a little on top so the values are not just the random ones.
    a.step(test::inputAt(0.0, Vec2(0.0, 0.785), Vec2::Zero()));
    a.step(test::inputAt(0.001, Vec2(0.0, 0.785), Vec2(-0.6, 0.4)));
    const auto blob = a.saveLearnedState();
    NnItsmController b(NnItsmParams{});
    b.loadLearnedState(blob);
    ASSERT_EQ(a.adaptiveState().size(), b.adaptiveState().size());
    EXPECT_EQ(std::memcmp(a.adaptiveState().data(), b.adaptiveState().data(),
                          sizeof(double) * static_cast<std::size_t>(a.adaptiveState().size())),
              0);
    EXPECT_EQ(b.saveLearnedState(), blob);
}

TEST(LearnedState, HeaderCarriesKindJointsAndHiddenSizes) {
    NnItsmParams p;
    p.hidden = {4, 6, 3, 2};
    NnItsmController c(p);
    const LearnedState s = decodeLearnedState(c.saveLearnedState());
    EXPECT_EQ(s.kind, "nn-itsm");
    EXPECT_EQ(s.joints, 2);
    EXPECT_EQ(s.shape, (std::vector<std::uint32_t>{4, 6, 3, 2}));
    EXPECT_EQ(static_cast<long>(s.values.size()), c.adaptiveState().size());
}

// verifies: RC-28
TEST(LearnedState, RefusesOtherHiddenSizesSayingWhy) {
    NnItsmParams small;
    small.hidden = {5, 5, 5, 5};
    NnItsmParams large;
    large.hidden = {8, 5, 5, 5};
    NnItsmController from(small);
    NnItsmController to(large);
    const std::string why = loadError(to, from.saveLearnedState());
    EXPECT_NE(why.find("hidden sizes M=5, C=5, G=5, D=5"), std::string::npos) << why;
    EXPECT_NE(why.find("M=8"), std::string::npos) << why;
    EXPECT_EQ(to.adaptiveState().norm(), 0.0);  // nothing half-loaded
}

// verifies: RC-28
TEST(LearnedState, RefusesCorruptTruncatedForeignAndOtherKinds) {
    NnItsmController c(NnItsmParams{});
    test::loadRandomState(c, 2, 1.0);
    auto blob = c.saveLearnedState();
    NnItsmController target(NnItsmParams{});

    auto corrupt = blob;
    corrupt[corrupt.size() / 2] ^= 0x01;
    EXPECT_NE(loadError(target, corrupt).find("checksum"), std::string::npos);

    const std::vector<std::uint8_t> truncated(blob.begin(), blob.begin() + 30);
    EXPECT_NE(loadError(target, truncated).find("truncated"), std::string::npos);

    const std::vector<std::uint8_t> foreign{'S', 'Q', 'L', 'i', 't', 'e', 0, 0, 0, 0};
    EXPECT_NE(loadError(target, foreign).find("magic"), std::string::npos);

    LearnedState other = decodeLearnedState(blob);
    other.kind = "berghuis";
    EXPECT_NE(loadError(target, encodeLearnedState(other)).find("'berghuis', not 'nn-itsm'"),
              std::string::npos);

    LearnedState nan_state = decodeLearnedState(blob);
    nan_state.values[3] = std::nan("");
    EXPECT_NE(loadError(target, encodeLearnedState(nan_state)).find("non-finite"),
              std::string::npos);

    auto future = blob;
    future[4] = 9;  // format version
    EXPECT_NE(loadError(target, future).find("version 9"), std::string::npos);
    EXPECT_EQ(target.adaptiveState().norm(), 0.0);
}

}  // namespace exo
