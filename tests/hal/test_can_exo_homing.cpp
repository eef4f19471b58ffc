// The joint zero by homing (issue 26): the drives' own homing with each of the EPOS2's methods
// against the emulated bench (whose index pulses, switches and motor wiring the master does not
// know), the transmission's angles against the plant's truth afterwards, and the refusals
// before torque: not homed since power-on, a power cycle, another drive's serial number.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "hal/can_exo.h"
#include "hal/epos2/emulated_drives.h"
#include "homing_helpers.h"

namespace exo::hal::test {
namespace {

constexpr double kDt = 0.001;
const Vec2 kPowerOn(0.3, 1.2);  // away from the rest posture

struct Bench {
    explicit Bench(const DriveConfig& config = driveConfigFor(PlantParams{}))
        : drives(PlantParams{}, parseSubject("exo"), kDt, 1, deviceAt(kPowerOn), config),
          exo(drives.masterBus(), config, kDt) {}
    static EmulatedDevice deviceAt(const Vec2& posture) {
        EmulatedDevice d;
        d.power_on_posture = posture;
        return d;
    }
    Vec2 truth() const { return drives.plant().simulator().position(); }

    EmulatedDrives drives;
    CanExo exo;
};

// verifies: RC-45
TEST(MasterHoming, ASessionIsRefusedBeforeTheDrivesAreHomedNamingTheJointAndWhatToDo) {
    Bench bench;
    try {
        bench.exo.configure();
        FAIL() << "configured drives that were never homed";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("the shoulder has not been homed since the drive's power-on"),
                  std::string::npos)
            << what;
        EXPECT_NE(what.find("exorehab-cli device home"), std::string::npos) << what;
    }
}

// verifies: RC-45 RC-46
TEST(MasterHoming, TheDefaultMethodsFindTheJointZeroWhereverTheArmWasAtPowerOn) {
    Bench bench;
    homeDrives(bench.exo);  // drives.yaml's: the limit switches and their indexes
    enableAndRelease(bench.exo);
    HardwareReading r;
    ASSERT_EQ(bench.exo.read(r), HwStatus::Ok);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_TRUE(r.referenced[j]);
        // One encoder count of the joint is 1 / 31831 rad at the elbow.
        EXPECT_NEAR(r.q[j], bench.truth()[j], 2e-4) << kJointNames[j];
        EXPECT_NEAR(r.q[j], kDefaultHomeAngle[j], 0.01) << kJointNames[j];
    }
}

class EachMethod : public ::testing::TestWithParam<int> {};

// Every index method ends on an index pulse: the motor's true angle there is the index's.
// verifies: RC-45
TEST_P(EachMethod, EndsOnAnIndexPulseOfTheMotor) {
    DriveConfig config = driveConfigFor(PlantParams{});
    const int method = GetParam();
    for (auto& joint : config.joints) joint.homing_method = method;
    Bench bench(config);
    const EmulatedDevice device;
    homeDrives(bench.exo);
    const Vec2 home = bench.truth();
    for (int j = 0; j < kJoints; ++j) {
        const EmulatedJointDevice& d = device.joints[j];
        const double motor = d.polarity * PlantParams{}.actuators[j].gear_ratio * home[j];
        const double turn = 2.0 * std::numbers::pi;
        const double phase = std::fmod(std::fmod(motor - d.index_angle, turn) + turn, turn);
        EXPECT_LT(std::min(phase, turn - phase), 0.02) << kJointNames[j] << " method " << method;
    }
}

std::string methodName(const ::testing::TestParamInfo<int>& param) {
    std::string name = homingMethodName(param.param);
    for (char& c : name) c = c == '-' ? '_' : c;
    return name;
}

INSTANTIATE_TEST_SUITE_P(Methods, EachMethod, ::testing::Values(1, 2, 33, 34), methodName);

// verifies: RC-45
TEST(MasterHoming, TheCurrentThresholdMethodEndsNearItsStopOnAnIndex) {
    DriveConfig config = driveConfigFor(PlantParams{});
    // Against the stops the joints' motors reach turning positive: the shoulder's high stop,
    // the elbow's low one (its motor is reversed).
    for (auto& joint : config.joints) joint.homing_method = -1;
    Bench bench(config);
    homeDrives(bench.exo);
    const Vec2 home = bench.truth();
    const PlantParams plant;
    EXPECT_NEAR(home[0], plant.stops[0].position_max, 0.1);
    EXPECT_NEAR(home[1], plant.stops[1].position_min, 0.1);
}

// verifies: RC-49
TEST(MasterHoming, APowerCycleEndsTheSessionAndTheNextOneIsRefused) {
    Bench bench;
    homeDrives(bench.exo);
    enableAndRelease(bench.exo);
    bench.drives.inject(EmulatedFault::PowerCycle, 1);
    HardwareReading r;
    HwStatus status = HwStatus::Ok;
    for (int k = 0; k < 10 && status == HwStatus::Ok; ++k) status = bench.exo.read(r);
    ASSERT_EQ(status, HwStatus::Fault);
    EXPECT_NE(std::string(bench.exo.fault().message.data()).find("restarted (boot-up message)"),
              std::string::npos)
        << bench.exo.fault().message.data();
    try {
        bench.exo.configure();
        FAIL() << "a power-cycled drive was configured for a session";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("the elbow has not been homed"), std::string::npos)
            << e.what();
    }
}

// verifies: RC-48
TEST(MasterHoming, AnotherDrivesSerialNumberIsRefused) {
    Bench bench;
    homeDrives(bench.exo);
    bench.exo.setExpectedSerials({EmulatedDevice{}.joints[0].serial_number, 0x12345678u});
    try {
        bench.exo.configure();
        FAIL() << "accepted a drive that is not the commissioned one";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("drive elbow (node 2)"), std::string::npos) << what;
        EXPECT_NE(what.find("is not the commissioned drive's (0x12345678)"), std::string::npos)
            << what;
    }
}

}  // namespace
}  // namespace exo::hal::test
