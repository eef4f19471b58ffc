// Seed 001, section IV, reproduced: the payload arm (2 kg, estimate from 0) follows the
// straight line in 1.5 s and holds, 6 s, velocity noise sigma = 0.05 rad/s. Slotine-Li
// (Kd = 25, lambda0 = 1, Gamma = 15) and Berghuis (Kp = 75, Kd = 40, lambda0 = 0.5,
// Gamma = 15) both track; after 1.5 s the Slotine-Li payload estimate drifts, the
// Berghuis one does not. Without noise neither drifts.
#include <gtest/gtest.h>

#include "service_test_support.h"

namespace exo {
namespace {

struct StudyRun {
    TrackingSummary summary;
    double drift = 0.0;  // kg/s from 1.5 s to the end
};

StudyRun runStudy(const char* kind, double sigma, std::uint64_t seed = 1) {
    services::RunRequest request;  // the defaults are the paper's settings
    request.controller = kind;
    request.plant = "payload-arm";
    request.velocity_noise = sigma;
    request.seed = seed;
    request.approach = false;  // the study's own start, as the paper runs it
    const services::ResolvedRun run = services::resolveRun(request);
    auto controller = makeController(run.config, run.plant);
    EXPECT_EQ(controller->parameters()[0], 0.0);  // the estimate starts at 0
    const services::SessionReport r = test::simulate(run, *controller);
    EXPECT_EQ(r.loop.final_state, SessionState::Completed) << r.end_reason;
    return {r.summary, r.parameter_drift.at(0)};
}

TEST(PayloadStudy, WithVelocityNoiseSlotineLiDriftsAndBerghuisDoesNot) {
    const StudyRun sl = runStudy("slotine-li", 0.05);
    const StudyRun bon = runStudy("berghuis", 0.05);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_LE(sl.summary.max_abs_error[j], 0.05) << "Slotine-Li joint " << j + 1;
        EXPECT_LE(bon.summary.max_abs_error[j], 0.05) << "Berghuis joint " << j + 1;
    }
    EXPECT_GE(sl.drift, 0.05);
    EXPECT_LE(std::abs(bon.drift), 0.001);
}

TEST(PayloadStudy, TheDriftIsTheNoiseNotTheSeed) {
    for (std::uint64_t seed : {2u, 3u}) {
        EXPECT_GE(runStudy("slotine-li", 0.05, seed).drift, 0.05) << seed;
        EXPECT_LE(std::abs(runStudy("berghuis", 0.05, seed).drift), 0.001) << seed;
    }
}

TEST(PayloadStudy, WithoutNoiseNeitherDrifts) {
    for (const char* kind : {"slotine-li", "berghuis"}) {
        const StudyRun r = runStudy(kind, 0.0);
        EXPECT_LE(std::abs(r.drift), 0.001) << kind;
        for (int j = 0; j < kJoints; ++j) EXPECT_LE(r.summary.max_abs_error[j], 0.05) << kind;
    }
}

}  // namespace
}  // namespace exo
