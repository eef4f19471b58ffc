// The same session through each backend: the seed-000 protocol for s2 gives the same
// tracking figures through can-emulated as through sim.
#include <gtest/gtest.h>

#include "core/control/nn_itsm_controller.h"
#include "core/metrics/tracking_metrics.h"
#include "hal/hardware_backend.h"
#include "hal/hardware_loop.h"

namespace exo::hal {
namespace {

TrackingSummary runProtocol(const std::string& backend_name) {
    NnItsmController controller(NnItsmParams{});
    const double dt = controller.params().dt;
    PlantChoice plant;
    plant.subject = parseSubject("s2");
    HardwareBackendOptions options;
    options.name = backend_name;
    options.drives = driveConfigFor(plant.params);
    const Exercise exercise = paperProtocol();
    HardwareBackend backend = makeHardwareBackend(options, plant, dt, 1, startPosition(exercise));
    TrackingMetrics metrics(dt, controller.params().delta, backend.hardware->torqueLimits());
    StepObserver* observers[] = {&metrics};
    const ExerciseTrajectory trajectory(exercise);
    const HardwareLoopResult r =
        runHardwareLoop(*backend.hardware, controller, trajectory, 40.0, dt, observers);
    EXPECT_FALSE(r.faulted) << r.fault.message.data();
    EXPECT_EQ(r.steps, 40000);
    return metrics.summary();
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

// The sim backend over ExoHardware is the simulator's closed loop, step for step.
TEST(BackendTracking, SimBackendEqualsTheClosedLoop) {
    NnItsmController controller(NnItsmParams{});
    Simulator sim(PlantParams{}, parseSubject("s2"), 0.001, 1);
    TrackingMetrics metrics(0.001, controller.params().delta, sim.torqueLimits());
    StepObserver* observers[] = {&metrics};
    runClosedLoop(sim, controller, paperProtocol(), 40.0, observers);
    const TrackingSummary direct = metrics.summary();
    const TrackingSummary through_hal = runProtocol("sim");
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(direct.rms_error[j], through_hal.rms_error[j]);
        EXPECT_EQ(direct.peak_abs_u[j], through_hal.peak_abs_u[j]);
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
