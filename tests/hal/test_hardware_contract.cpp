// ExoHardware's contract (core/hardware/exo_hardware.h), one suite for every backend:
// SimulatedExo, and CanExo over the virtual bus with the two emulated EPOS2 drives.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "hal/can_exo.h"
#include "hal/epos2/emulated_drives.h"
#include "hal/simulated_exo.h"

namespace exo::hal {
namespace {

constexpr double kDt = 0.001;
const Vec2 kStart(0.2, 0.8);

struct SimBackend {
    static constexpr const char* kName = "SimulatedExo";
    SimulatedExo exo{PlantParams{}, parseSubject("s2"), kDt, 1, kStart};
};

struct CanBackend {
    static constexpr const char* kName = "CanExoOverVirtualBus";
    static DriveConfig config() { return driveConfigFor(PlantParams{}); }
    EmulatedDrives drives{PlantParams{}, parseSubject("s2"), kDt, 1, kStart, config()};
    CanExo exo{drives.masterBus(), config(), kDt};
};

template <class Backend>
class HardwareContract : public ::testing::Test {
  protected:
    // One control period: read, then write; the statuses of both.
    std::pair<HwStatus, HwStatus> cycle(const Vec2& torque) {
        const HwStatus r = hw.read(reading);
        return {r, hw.write(torque)};
    }
    void start() {
        hw.configure();
        hw.activate();
        ASSERT_EQ(hw.state(), HardwareState::Active);
    }
    std::string message() const { return hw.fault().message.data(); }

    Backend backend;
    ExoHardware& hw = backend.exo;
    HardwareReading reading;
};

struct BackendNames {
    template <class T>
    static std::string GetName(int) {
        return T::kName;
    }
};

using Backends = ::testing::Types<SimBackend, CanBackend>;
TYPED_TEST_SUITE(HardwareContract, Backends, BackendNames);

TYPED_TEST(HardwareContract, ReadBeforeConfigureIsNotActiveAndLeavesTheSampleAlone) {
    EXPECT_EQ(this->hw.state(), HardwareState::Unconfigured);
    this->reading.q = Vec2(42.0, 43.0);
    this->reading.time = -1.0;
    EXPECT_EQ(this->hw.read(this->reading), HwStatus::NotActive);
    EXPECT_EQ(this->reading.q, Vec2(42.0, 43.0));
    EXPECT_EQ(this->reading.time, -1.0);
    EXPECT_EQ(this->hw.write(Vec2(1.0, 1.0)), HwStatus::NotActive);
    EXPECT_EQ(this->hw.fault().code, FaultCode::None);
    EXPECT_THROW(this->hw.activate(), std::runtime_error);
    EXPECT_EQ(this->hw.state(), HardwareState::Unconfigured);
    this->hw.deactivate();  // harmless
    EXPECT_EQ(this->hw.state(), HardwareState::Unconfigured);
}

// master: (CanExo) the drives' positions count from 0 at power-on: q is the start posture only
// after homing, with home_angle
TYPED_TEST(HardwareContract, LifecycleConfigureActivateDeactivate) {
    this->hw.configure();
    EXPECT_EQ(this->hw.state(), HardwareState::Configured);
    EXPECT_EQ(this->cycle(Vec2(1.0, 1.0)), std::make_pair(HwStatus::Ok, HwStatus::NotActive));
    EXPECT_NEAR(this->reading.q[0], kStart[0], 1e-3);
    EXPECT_NEAR(this->reading.q[1], kStart[1], 1e-3);
    this->hw.activate();
    EXPECT_EQ(this->hw.state(), HardwareState::Active);
    EXPECT_THROW(this->hw.activate(), std::runtime_error);  // only from Configured
    EXPECT_EQ(this->hw.state(), HardwareState::Active);
    EXPECT_EQ(this->cycle(Vec2(1.0, 1.0)), std::make_pair(HwStatus::Ok, HwStatus::Ok));
    this->hw.deactivate();
    EXPECT_EQ(this->hw.state(), HardwareState::Configured);
    EXPECT_EQ(this->cycle(Vec2(1.0, 1.0)), std::make_pair(HwStatus::Ok, HwStatus::NotActive));
    this->hw.activate();  // and on again
    EXPECT_EQ(this->cycle(Vec2(1.0, 1.0)), std::make_pair(HwStatus::Ok, HwStatus::Ok));
    this->hw.configure();  // from Active: deactivated first
    EXPECT_EQ(this->hw.state(), HardwareState::Configured);
    EXPECT_EQ(this->hw.write(Vec2(1.0, 1.0)), HwStatus::NotActive);
}

// verifies: RC-7
TYPED_TEST(HardwareContract, AFaultIsKeptUntilConfigure) {
    this->start();
    this->cycle(Vec2(1.0, 1.0));
    this->hw.enterSafeState(FaultCode::SafetyTrip, "tracking error too large");
    EXPECT_EQ(this->hw.state(), HardwareState::Error);
    EXPECT_EQ(this->hw.fault().code, FaultCode::SafetyTrip);
    EXPECT_EQ(this->message(), "tracking error too large");
    this->hw.deactivate();
    EXPECT_EQ(this->hw.state(), HardwareState::Error) << "deactivate() cleared the fault";
    this->hw.enterSafeState(FaultCode::None, "orderly stop");
    EXPECT_EQ(this->hw.state(), HardwareState::Error) << "an orderly stop cleared the fault";
    EXPECT_THROW(this->hw.activate(), std::runtime_error);
    EXPECT_EQ(this->hw.state(), HardwareState::Error);
    EXPECT_EQ(this->cycle(Vec2(1.0, 1.0)), std::make_pair(HwStatus::Fault, HwStatus::Fault));
    EXPECT_EQ(this->hw.fault().code, FaultCode::SafetyTrip);
    this->hw.configure();
    EXPECT_EQ(this->hw.state(), HardwareState::Configured);
    EXPECT_EQ(this->hw.fault().code, FaultCode::None);
    EXPECT_EQ(this->message(), "");
    this->hw.activate();
    EXPECT_EQ(this->cycle(Vec2(1.0, 1.0)), std::make_pair(HwStatus::Ok, HwStatus::Ok));
}

// verifies: RC-7
TYPED_TEST(HardwareContract, TheFirstFaultIsKept) {
    this->start();
    this->cycle(Vec2(1.0, 1.0));
    EXPECT_EQ(this->hw.write(Vec2(std::nan(""), 0.0)), HwStatus::Fault);
    EXPECT_EQ(this->hw.fault().code, FaultCode::NonFiniteCommand);
    const std::string first = this->message();
    EXPECT_FALSE(first.empty());
    this->hw.enterSafeState(FaultCode::EmergencyStop, "operator pressed the emergency stop");
    EXPECT_EQ(this->hw.write(Vec2(std::nan(""), 0.0)), HwStatus::Fault);
    EXPECT_EQ(this->hw.fault().code, FaultCode::NonFiniteCommand);
    EXPECT_EQ(this->message(), first);
}

// master: (CanExo) RPDO1 (type 1) acts at the next SYNC: the shutdown of the safe state / stop
// needs an asynchronous RPDO (README: RPDO2, type 255)
// verifies: RC-7
TYPED_TEST(HardwareContract, TheSafeStateGivesZeroTorqueFromThenOn) {
    this->start();
    for (int k = 0; k < 5; ++k) this->cycle(Vec2(2.0, 1.0));
    EXPECT_GT(std::abs(this->reading.torque_measured[0]), 1.0) << "no torque before";
    this->hw.enterSafeState(FaultCode::SafetyTrip, "velocity limit");
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(this->cycle(Vec2(2.0, 1.0)), std::make_pair(HwStatus::Fault, HwStatus::Fault));
        EXPECT_EQ(this->reading.torque_measured, Vec2::Zero()) << "period " << k;
    }
    EXPECT_EQ(this->hw.state(), HardwareState::Error);
    EXPECT_EQ(this->message(), "velocity limit");
}

// master: (CanExo) RPDO1 (type 1) acts at the next SYNC: the shutdown of the safe state / stop
// needs an asynchronous RPDO (README: RPDO2, type 255)
TYPED_TEST(HardwareContract, AnOrderlyStopGoesBackToConfigured) {
    this->start();
    for (int k = 0; k < 5; ++k) this->cycle(Vec2(2.0, 1.0));
    this->hw.enterSafeState(FaultCode::None, "session completed");
    EXPECT_EQ(this->hw.state(), HardwareState::Configured);
    EXPECT_EQ(this->hw.fault().code, FaultCode::None);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(this->cycle(Vec2(2.0, 1.0)), std::make_pair(HwStatus::Ok, HwStatus::NotActive));
        EXPECT_EQ(this->reading.torque_measured, Vec2::Zero());
    }
}

// What the actuators gave: the command within the limits, the limit beyond them.
// master: (CanExo) the elbow's motor is wired -1, the output current limit is 10 A at power-on
// (0x6410 sub 2), RPDO1 acts at the next SYNC; and the TPDOs now arrive 628 us after the SYNC
// (classic mapping, 1 Mbit/s, 150 us processing), past tpdo_wait_s = 0.5 ms, and can-emulated's
// clock jumps to the next period as the SYNC is sent, after read() took its time
TYPED_TEST(HardwareContract, MeasuredTorqueIsWhatTheCommandMade) {
    this->start();
    const Vec2 command(3.479, -1.25);
    for (int k = 0; k < 3; ++k) this->cycle(command);
    // CanExo: the current goes over the bus in mA, about 3.5 mN m of joint torque.
    EXPECT_NEAR(this->reading.torque_measured[0], command[0], 5e-3);
    EXPECT_NEAR(this->reading.torque_measured[1], command[1], 5e-3);
    const Vec2 limits = this->hw.torqueLimits();
    for (int k = 0; k < 3; ++k) this->cycle(Vec2(1000.0, -1000.0));
    EXPECT_NEAR(this->reading.torque_measured[0], limits[0], 5e-3);
    EXPECT_NEAR(this->reading.torque_measured[1], -limits[1], 5e-3);
}

// master: (CanExo) take the cycle's time after the SYNC is sent: can-emulated's clock jumps to the
// next period as the SYNC goes out
TYPED_TEST(HardwareContract, SampleTimesAdvanceOnePeriodPerCycle) {
    this->start();
    this->hw.read(this->reading);
    const double first = this->reading.time;
    for (int k = 0; k < 10; ++k) this->cycle(Vec2::Zero());
    EXPECT_NEAR(this->reading.time - first, 10 * kDt, 1e-9);
}

}  // namespace
}  // namespace exo::hal
