// The same session through each backend: the seed-000 protocol for s2 gives the same
// tracking figures through can-emulated as through sim, both through the supervised loop.
#include <gtest/gtest.h>

#include "hal/hardware_backend.h"
#include "service_test_support.h"

namespace exo::hal {
namespace {

TrackingSummary runProtocol(const std::string& backend_name) {
    const services::ResolvedRun run = test::resolve("s2");
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions options;
    options.backend = backend_name;
    const services::SessionReport r = test::simulate(run, *controller, options);
    EXPECT_EQ(r.loop.final_state, SessionState::Completed) << r.end_reason;
    EXPECT_EQ(r.summary.steps, 40000);
    return r.summary;
}

// master: (and services) the drives count from 0 at power-on: q reads 0 (not the start posture)
// until the drives are homed and home_angle applied; the setpoint is a motor current (elbow wired
// -1), RPDO1 acts at the next SYNC, the brake needs output 1 and output 2 ready/fault, the TPDOs
// arrive 628 us after the SYNC and the SYNC's time must be taken after it is sent (hal/README.md)
TEST(BackendTracking, CanEmulatedMatchesSimWithinTenPercentRms) {
    const TrackingSummary sim = runProtocol("sim");
    const TrackingSummary can = runProtocol("can-emulated");
    for (int j = 0; j < kJoints; ++j) {
        const double a = sim.rms_error_after_settle[j];
        const double b = can.rms_error_after_settle[j];
        EXPECT_GT(a, 0.0);
        EXPECT_LE(std::abs(a - b), 0.10 * a) << "joint " << j + 1 << ": sim " << a << ", can " << b;
    }
}

TEST(BackendChoice, UnknownNamesAndPlantsAreRefused) {
    PlantChoice plant;
    HardwareBackendOptions options;
    options.name = "canbus";
    EXPECT_THROW(makeHardwareBackend(options, plant, 0.001, 1, Vec2::Zero()),
                 std::invalid_argument);
    options.name = "can-emulated";
    plant.kind = PlantKind::PayloadArm;
    EXPECT_THROW(makeHardwareBackend(options, plant, 0.001, 1, Vec2::Zero()),
                 std::invalid_argument);
}

}  // namespace
}  // namespace exo::hal
