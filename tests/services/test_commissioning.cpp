// Commissioning a device with no patient attached (issue 26) on the emulated bench, through
// the shared service: the direction check, the drives' own homing, the move to rest; a
// reversed motor caught before any session; a session refused before homing, and one on a
// bench powered up away from rest that starts where the arm really is.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/config/controller_factory.h"
#include "services/device/commissioning.h"
#include "services/session/session_backend.h"
#include "services/session/session_service.h"

namespace exo::services {
namespace {

const Vec2 kPowerOn(0.3, 1.2);

ResolvedRun deviceRun() {
    RunRequest request;
    request.subject = "exo";
    request.duration = 2.0;
    return resolveRun(request);
}

hal::HardwareBackend emulatedBench(const ResolvedRun& run, const std::string& drives_path = "") {
    return makeSessionBackend("can-emulated", run, 1, drives_path, false, kPowerOn, true);
}

// verifies: RC-45 RC-46 RC-47 RC-48
TEST(Commissioning, TheDefaultBenchIsHomedCheckedAndBroughtToRest) {
    const ResolvedRun run = deviceRun();
    hal::HardwareBackend bench = emulatedBench(run);
    CommandMailbox commands;
    const CommissioningRecord record = commissionDevice(bench, run, {}, commands);
    ASSERT_TRUE(record.ok) << record.outcome;
    EXPECT_TRUE(record.moved_to_rest);
    for (int j = 0; j < kJoints; ++j) {
        ASSERT_TRUE(record.joints[j]);
        const JointCommissioning& c = *record.joints[j];
        EXPECT_EQ(c.measured_direction, 1) << kJointNames[j];
        EXPECT_TRUE(c.homed);
        EXPECT_NE(c.identity.serial_number, 0u);
        // The emulated bench's index is 0.40 / 0.45 of a motor turn past its low switches.
        EXPECT_NEAR(c.switch_to_index_turns, j == 0 ? 0.40 : 0.45, 0.01) << kJointNames[j];
        EXPECT_EQ(c.parameters.output_current_ma, 12000);
        EXPECT_LT(c.parameters.software_limit_min, c.parameters.software_limit_max);
    }
    // At the paper's rest posture, and the master's angles are the arm's.
    EXPECT_NEAR(record.rest_posture[0], 0.0, 0.01);
    EXPECT_NEAR(record.rest_posture[1], 0.785, 0.01);
    EXPECT_LT((record.rest_posture - bench.true_posture()).cwiseAbs().maxCoeff(), 2e-3);
    EXPECT_TRUE(record.warnings.empty());
}

std::string writeDrives(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + name;
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return path;
}

// verifies: RC-47
TEST(Commissioning, AMotorMountedTheOtherWayThanDrivesYamlSaysIsCaughtAgainstGravity) {
    const ResolvedRun run = deviceRun();
    // drives.yaml says the elbow's motor turns with the joint; on this bench it does not. An
    // index-only homing does not see it (the drive homes in its own coordinates): from the
    // power-on posture's 1.2 rad its motor-negative index is at 1.207743 rad, where this file
    // rightly puts the home.
    const std::string path =
        writeDrives("mirrored-drives.yaml",
                    "drives:\n  elbow:\n    direction: 1\n    homing_method: 33\n    home_angle: "
                    "1.207743\n");
    hal::HardwareBackend bench = emulatedBench(run, path);
    CommandMailbox commands;
    const CommissioningRecord record = commissionDevice(bench, run, {}, commands);
    EXPECT_FALSE(record.ok);
    ASSERT_TRUE(record.joints[1]);
    EXPECT_EQ(record.joints[1]->measured_direction, -1);
    EXPECT_NE(record.outcome.find("Set drives.elbow.direction: -1"), std::string::npos)
        << record.outcome;
    EXPECT_FALSE(record.moved_to_rest);
}

// verifies: RC-47
TEST(Commissioning, SwappedMotorLeadsAreCaughtBeforeTheHoming) {
    const ResolvedRun run = deviceRun();
    hal::HardwareBackendOptions o;
    o.name = "can-emulated";
    o.drives = sessionDriveConfig(run, "");
    o.without_subject = true;
    o.device.power_on_posture = kPowerOn;
    o.device.joints[0].leads_swapped = true;
    hal::HardwareBackend bench =
        hal::makeHardwareBackend(o, run.plant, run.config.period, 1, kPowerOn);
    CommandMailbox commands;
    const CommissioningRecord record = commissionDevice(bench, run, {}, commands);
    EXPECT_FALSE(record.ok);
    ASSERT_TRUE(record.joints[0]);
    EXPECT_EQ(record.joints[0]->measured_direction, -1);
    EXPECT_FALSE(record.joints[0]->homed);
    EXPECT_NE(record.outcome.find("motor leads are swapped"), std::string::npos) << record.outcome;
}

// verifies: RC-45
TEST(Commissioning, AHomingToTheWrongSwitchNamesTheDirectionAndTheWiring) {
    const ResolvedRun run = deviceRun();
    const std::string path = writeDrives(
        "wrong-switch-drives.yaml", "drives:\n  elbow:\n    direction: 1\n    homing_method: 1\n");
    hal::HardwareBackend bench = emulatedBench(run, path);
    CommandMailbox commands;
    const CommissioningRecord record = commissionDevice(bench, run, {}, commands);
    EXPECT_FALSE(record.ok);
    EXPECT_NE(record.outcome.find("homing error"), std::string::npos) << record.outcome;
    EXPECT_NE(record.outcome.find("motor's direction"), std::string::npos) << record.outcome;
}

// verifies: RC-45
TEST(Commissioning, ASessionBeforeHomingIsRefusedNamingWhatToDo) {
    RunRequest request;
    request.duration = 1.0;
    const ResolvedRun run = resolveRun(request);
    auto controller = makeController(run.config, run.plant);
    SessionOptions options;
    options.backend = "can-emulated";
    SessionControl control;
    try {
        runSession(run, *controller, options, control);
        FAIL() << "a session ran on drives never homed";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("has not been homed since the drive's power-on"), std::string::npos)
            << what;
        EXPECT_NE(what.find("exorehab-cli device home"), std::string::npos) << what;
    }
}

class FirstSample final : public SessionListener {
  public:
    void onSample(const TelemetrySample& s) override {
        if (!seen) first = s;
        seen = true;
    }
    void onEvent(const SessionEvent&) override {}
    bool seen = false;
    TelemetrySample first;
};

// verifies: RC-45 RC-46 RC-55
TEST(Commissioning, ASessionOnABenchPoweredUpAwayFromRestStartsWhereTheArmReallyIs) {
    RunRequest request;
    request.duration = 3.0;
    const ResolvedRun run = resolveRun(request);
    auto controller = makeController(run.config, run.plant);
    SessionOptions options;
    options.backend = "can-emulated";
    options.home = true;
    options.power_on_posture = kPowerOn;
    SessionControl control;
    FirstSample listener;
    const SessionReport r = runSession(run, *controller, options, control, &listener);
    ASSERT_EQ(r.loop.final_state, SessionState::Completed) << r.end_reason;
    ASSERT_TRUE(r.commissioning);
    ASSERT_TRUE(listener.seen);
    // It began at the rest posture the homing brought the arm to, measured right.
    EXPECT_LT((listener.first.q - r.commissioning->rest_posture).cwiseAbs().maxCoeff(), 2e-3);
    EXPECT_LT(r.summary.max_abs_error.maxCoeff(), 2.0 * 0.0174533);
}

}  // namespace
}  // namespace exo::services
