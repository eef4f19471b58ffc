// The same session through each backend: the seed-000 protocol for s2 gives the same
// tracking figures through can-emulated as through sim, both through the supervised loop.
#include <gtest/gtest.h>

#include "assessment_test_support.h"
#include "hal/hardware_backend.h"
#include "service_test_support.h"

namespace exo::hal {
namespace {

TrackingSummary runProtocol(const std::string& backend_name) {
    const services::ResolvedRun run = test::resolve("s2");
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions options;
    options.backend = backend_name;
    // The CAN drives count from 0 at their power-on: commissioned (homed) first, on the same
    // drives, the arm powered on with its forearm hanging (assessment_test_support.h says why).
    if (backend_name != "sim") {
        options.home = true;
        options.power_on_posture = test::kCanPowerOnPosture;
    }
    const services::SessionReport r = test::simulate(run, *controller, options);
    EXPECT_EQ(r.loop.final_state, SessionState::Completed) << r.end_reason;
    EXPECT_EQ(r.summary.steps, 40000);
    return r.summary;
}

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

// A backend the caller holds (commissioning's move to rest, the GUI's bench) runs with its own
// drives: the control gap is checked against their watch of the master, not the default file's.
TEST(BackendChoice, AHeldBackendIsCheckedAgainstItsOwnDrives) {
    services::ResolvedRun run = test::resolve("s2", 1.0, true);
    run.config_file.session.safety.max_control_gap = 0.5;  // above the default drives' 40 ms
    HardwareBackendOptions options;
    options.name = "can-emulated";
    options.device.power_on_posture = test::kCanPowerOnPosture;
    options.drives = driveConfigFor(run.plant.params);
    options.drives.master_heartbeat_timeout_ms = 2000;
    for (int j = 0; j < kJoints; ++j) {
        options.drives.joints[j].homing_method = 35;  // homed where the arm is
        options.drives.joints[j].home_angle = options.device.power_on_posture[j];
    }
    auto backend = std::make_shared<HardwareBackend>(
        makeHardwareBackend(options, run.plant, run.config.period, run.seed, Vec2::Zero()));
    CommandMailbox commands;
    services::CommissioningOptions commissioning;
    commissioning.move_to_rest = false;
    const services::CommissioningRecord homed =
        services::commissionDevice(*backend, run, commissioning, commands);
    ASSERT_TRUE(homed.ok) << homed.outcome;
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions session;
    session.backend = "can-emulated";
    session.station_backend = backend;
    const services::SessionReport r = test::simulate(run, *controller, session);
    EXPECT_EQ(r.loop.final_state, SessionState::Completed) << r.end_reason;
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
