// The paper's protocol (seed 000, section 5) in simulation with the default
// configuration, through the supervised session (as `simulate` runs it): the figures
// the foundation issue asks for.
#include <gtest/gtest.h>

#include "core/control/nn_itsm_controller.h"
#include "service_test_support.h"

namespace exo {
namespace {

struct ProtocolRun {
    TrackingSummary summary;
    double model_at_start = 0.0;
};

ProtocolRun runProtocol(const std::string& subject, NnItsmController& controller) {
    test::CollectingListener listener;
    const services::SessionReport r =
        test::simulate(test::resolve(subject.c_str()), controller, {}, &listener);
    EXPECT_EQ(r.loop.final_state, SessionState::Completed) << r.end_reason;
    return {r.summary, listener.samples.at(0).u_model.norm()};
}

class PaperProtocol : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperProtocol, TracksWithinTheIssueFigures) {
    NnItsmController controller(NnItsmParams{});
    const ProtocolRun run = runProtocol(GetParam(), controller);
    const TrackingSummary& s = run.summary;
    const double delta = controller.params().delta;
    EXPECT_EQ(s.steps, 40000);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_LE(s.rms_error_after_settle[j], 0.01) << "joint " << j + 1;
        // The transient is over in about the paper's 5 s: from 6 s on, within 0.02 rad.
        EXPECT_LE(s.max_abs_error_after_settle[j], 0.02) << "joint " << j + 1;
        EXPECT_LE(s.peak_abs_u[j], PlantParams{}.torqueLimits()[j] + 1e-12);
    }
    EXPECT_LE(s.peak_s_norm_after_dead_zone_start, 1.25 * delta);
    EXPECT_EQ(s.saturated_steps, 0);
    // u_NN starts at zero (all weights zero) and carries a steady share afterwards.
    EXPECT_EQ(run.model_at_start, 0.0);
    EXPECT_GE(s.model_share_after_settle, 0.45);
}

INSTANTIATE_TEST_SUITE_P(ThreeCases, PaperProtocol, ::testing::Values("exo", "s1", "s2"));

TEST(PaperProtocol, TransientOfTheHeavySubjectsSettlesInAboutFiveSeconds) {
    for (const char* subject : {"s1", "s2"}) {
        NnItsmController controller(NnItsmParams{});
        const TrackingSummary s = runProtocol(subject, controller).summary;
        for (int j = 0; j < kJoints; ++j) {
            EXPECT_LE(s.settling_time[j], 6.0) << subject << " joint " << j + 1;  // |e| < 0.01
        }
    }
}

TEST(PaperProtocol, ReusedWeightsShrinkTheTransient) {
    NnItsmController first(NnItsmParams{});
    const TrackingSummary a = runProtocol("s2", first).summary;
    NnItsmController second(NnItsmParams{});
    second.loadLearnedState(first.saveLearnedState());
    const TrackingSummary b = runProtocol("s2", second).summary;
    EXPECT_LE(b.peak_s_norm, 0.3 * a.peak_s_norm);
    EXPECT_LT(b.integral_s_norm, a.integral_s_norm);
}

}  // namespace
}  // namespace exo
