// What a run request resolves to: the subject's range of motion from --rom-shoulder /
// --rom-elbow, and an exercise file's ramp-in reaching the session.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "service_test_support.h"

namespace exo {
namespace {

std::string resolveError(const services::RunRequest& request) {
    try {
        services::resolveRun(request);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

// verifies: RC-24 RC-1
TEST(RunRequest, RangeOfMotionNarrowsTheDevicesAndReachesTheSafetyLimits) {
    services::RunRequest request;
    request.range_of_motion[1] = services::JointRange{0.3, 1.9};  // the paper's elbow: 0.47..1.10
    const services::ResolvedRun run = services::resolveRun(request);
    EXPECT_EQ(run.range_of_motion[1].position_min, 0.3);
    EXPECT_EQ(run.range_of_motion[1].position_max, 1.9);
    EXPECT_EQ(run.range_of_motion[0].position_min, PlantParams{}.limits[0].position_min);
    EXPECT_EQ(run.range_of_motion[1].velocity_max, PlantParams{}.limits[1].velocity_max);
}

// verifies: RC-24
TEST(RunRequest, BadRangesOfMotionAreRefusedNamingTheOption) {
    services::RunRequest request;
    request.range_of_motion[0] = services::JointRange{0.5, 0.2};
    std::string e = resolveError(request);
    EXPECT_NE(e.find("--rom-shoulder 0.5 0.2: MIN must be a number below MAX"), std::string::npos)
        << e;
    request.range_of_motion[0].reset();
    request.range_of_motion[1] = services::JointRange{-1.0, 2.0};
    e = resolveError(request);
    EXPECT_NE(e.find("--rom-elbow -1 2"), std::string::npos) << e;
    EXPECT_NE(e.find("inside the device's range"), std::string::npos) << e;
    // Inside the device but too narrow for the exercise (the paper's shoulder reaches 0.63).
    request.range_of_motion[1].reset();
    request.range_of_motion[0] = services::JointRange{0.0, 0.5};
    e = resolveError(request);
    EXPECT_NE(e.find("does not fit the range of motion given by --rom-shoulder"), std::string::npos)
        << e;
    EXPECT_NE(e.find("joint 1 (shoulder)"), std::string::npos) << e;
    request.plant = "payload-arm";
    request.range_of_motion[0] = services::JointRange{0.0, 1.0};
    EXPECT_NE(resolveError(request).find("not for --plant payload-arm"), std::string::npos);
}

// verifies: RC-24 RC-1
TEST(RunRequest, ASessionRunsInsideTheRequestedRangeAndRecordsIt) {
    // The paper's elbow moves over [0.471, 1.100] rad and starts at pi/4: inside.
    services::RunRequest request;
    request.duration = 2.0;
    request.range_of_motion[1] = services::JointRange{0.46, 1.2};
    const services::ResolvedRun run = services::resolveRun(request);
    auto controller = makeController(run.config, run.plant);
    const services::SessionReport r = test::simulate(run, *controller);
    EXPECT_FALSE(r.aborted()) << r.end_reason;
    // The range the safety supervisor held the session to is in the session's snapshot.
    const std::string snapshot = services::configSnapshot(run, {});
    EXPECT_NE(snapshot.find("[0.46000000000000002, 1.2]"), std::string::npos) << snapshot;
}

// verifies: RC-27
TEST(RunRequest, AnExerciseFilesRampInReachesTheSession) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("exorehab-ramp-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "ramp.yaml").string();
    std::ofstream(file) << "exercise:\n  name: gentle\n  duration: 12\n  ramp_in: 4\n"
                           "  shoulder: {A: 0.4, B: 0.3, omega: 0.6, phi: 1.2}\n"
                           "  elbow: {A: 0.9, B: 0.3, omega: 0.6, phi: 0.4}\n";
    services::RunRequest request;
    request.exercise = file;
    request.duration = 6.0;
    const services::ResolvedRun run = services::resolveRun(request);
    EXPECT_EQ(run.exercise.ramp_in, 4.0);
    auto controller = makeController(run.config, run.plant);
    test::CollectingListener listener;
    const services::SessionReport r = test::simulate(run, *controller, {}, &listener);
    EXPECT_FALSE(r.aborted()) << r.end_reason;
    ASSERT_GT(listener.samples.size(), 5000u);
    // After the approach, the exercise starts at rest at A.
    const auto start = std::find_if(listener.samples.begin(), listener.samples.end(),
                                    [](const TelemetrySample& s) { return s.t == 0.0; });
    ASSERT_NE(start, listener.samples.end());
    EXPECT_EQ(start->q_des, Vec2(0.4, 0.9));
    EXPECT_EQ(start->dq_des, Vec2::Zero());
    // Half-way through the ramp the amplitude is half (r(1/2) = 1/2).
    for (const TelemetrySample& s : listener.samples) {
        if (std::fabs(s.t - 2.0) > 1e-9) continue;
        EXPECT_NEAR(s.q_des[0], 0.4 + 0.5 * 0.3 * std::sin(0.6 * 2.0 + 1.2), 1e-12);
    }
    std::ofstream(file) << "exercise:\n  name: gentle\n  duration: 12\n  ramp_in: 20\n"
                           "  shoulder: {A: 0.4, B: 0.3, omega: 0.6}\n"
                           "  elbow: {A: 0.9, B: 0.3, omega: 0.6}\n";
    EXPECT_NE(resolveError(request).find("'exercise.ramp_in' (20 s) must be shorter"),
              std::string::npos)
        << resolveError(request);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace exo
