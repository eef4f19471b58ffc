#include <gtest/gtest.h>

#include "hal/cia402/cia402_device.h"
#include "hal/cia402/cia402_driver.h"

namespace exo::hal::cia402 {
namespace {

// verifies: RC-20
TEST(Cia402Statusword, DecodesEveryStateIgnoringTheOtherBits) {
    EXPECT_EQ(decodeStatusword(0x0000), State::NotReadyToSwitchOn);
    EXPECT_EQ(decodeStatusword(0x0240), State::SwitchOnDisabled);
    EXPECT_EQ(decodeStatusword(0x0121), State::ReadyToSwitchOn);
    EXPECT_EQ(decodeStatusword(0x0233), State::SwitchedOn);
    EXPECT_EQ(decodeStatusword(0x0637), State::OperationEnabled);  // EPOS2: + target reached
    EXPECT_EQ(decodeStatusword(0x0017), State::QuickStopActive);
    EXPECT_EQ(decodeStatusword(0x001F), State::FaultReactionActive);
    EXPECT_EQ(decodeStatusword(0x0108), State::Fault);
    for (State s : {State::SwitchOnDisabled, State::ReadyToSwitchOn, State::SwitchedOn,
                    State::OperationEnabled, State::QuickStopActive, State::FaultReactionActive,
                    State::Fault}) {
        EXPECT_EQ(decodeStatusword(statuswordBits(s)), s) << stateName(s);
    }
}

struct Step {
    Target target;
    State from;
    std::uint16_t controlword;
};

class DriverTransition : public ::testing::TestWithParam<Step> {};

// The controlword for each (target, current state): one transition at a time.
TEST_P(DriverTransition, SendsTheCommandOfTheNextTransition) {
    const Step& s = GetParam();
    Driver d(0.5);
    d.setTarget(s.target, 0.0);
    EXPECT_EQ(d.update(statuswordBits(s.from), 0.0), s.controlword) << stateName(s.from);
    EXPECT_FALSE(d.reached());
}

INSTANTIATE_TEST_SUITE_P(
    AllTransitions, DriverTransition,
    ::testing::Values(
        Step{Target::OperationEnabled, State::SwitchOnDisabled, kShutdown},       // 2
        Step{Target::OperationEnabled, State::ReadyToSwitchOn, kSwitchOn},        // 3
        Step{Target::OperationEnabled, State::SwitchedOn, kEnableOperation},      // 4
        Step{Target::OperationEnabled, State::QuickStopActive, kDisableVoltage},  // 12
        Step{Target::OperationEnabled, State::Fault, kFaultReset},                // 15
        Step{Target::OperationEnabled, State::NotReadyToSwitchOn, kDisableVoltage},
        Step{Target::OperationEnabled, State::FaultReactionActive, kDisableVoltage},
        Step{Target::SwitchedOn, State::OperationEnabled, kSwitchOn},  // 5
        Step{Target::SwitchedOn, State::ReadyToSwitchOn, kSwitchOn},
        Step{Target::ReadyToSwitchOn, State::OperationEnabled, kShutdown},  // 8
        Step{Target::ReadyToSwitchOn, State::SwitchedOn, kShutdown},        // 6
        Step{Target::ReadyToSwitchOn, State::SwitchOnDisabled, kShutdown},
        Step{Target::SwitchOnDisabled, State::ReadyToSwitchOn, kDisableVoltage},   // 7
        Step{Target::SwitchOnDisabled, State::SwitchedOn, kDisableVoltage},        // 10
        Step{Target::SwitchOnDisabled, State::OperationEnabled, kDisableVoltage},  // 9
        Step{Target::QuickStop, State::OperationEnabled, kQuickStop},              // 11
        Step{Target::QuickStop, State::ReadyToSwitchOn, kDisableVoltage}));

// verifies: RC-20
TEST(Cia402Driver, ReachedOnlyWhenTheStatuswordSaysSo) {
    Driver d(0.5);
    d.setTarget(Target::OperationEnabled, 0.0);
    d.update(statuswordBits(State::SwitchedOn), 0.0);
    EXPECT_FALSE(d.reached());
    EXPECT_EQ(d.update(statuswordBits(State::OperationEnabled), 0.001), kEnableOperation);
    EXPECT_TRUE(d.reached());
    EXPECT_EQ(d.state(), State::OperationEnabled);
}

class DriverTimeout : public ::testing::TestWithParam<State> {};

// Every state on the way: stuck there longer than the timeout is flagged, not before.
// verifies: RC-20
TEST_P(DriverTimeout, FlagsAStateHeldPastTheTransitionTimeout) {
    const State stuck = GetParam();
    Driver d(0.5);
    d.setTarget(Target::OperationEnabled, 10.0);
    d.update(statuswordBits(stuck), 10.0);
    d.update(statuswordBits(stuck), 10.499);
    EXPECT_FALSE(d.timedOut());
    d.update(statuswordBits(stuck), 10.501);
    EXPECT_TRUE(d.timedOut()) << stateName(stuck);
    EXPECT_EQ(d.stuckIn(), stuck);
}

INSTANTIATE_TEST_SUITE_P(EveryState, DriverTimeout,
                         ::testing::Values(State::NotReadyToSwitchOn, State::SwitchOnDisabled,
                                           State::ReadyToSwitchOn, State::SwitchedOn,
                                           State::QuickStopActive, State::FaultReactionActive,
                                           State::Fault));

TEST(Cia402Driver, EachStateChangeRestartsTheTimeout) {
    Driver d(0.5);
    d.setTarget(Target::OperationEnabled, 0.0);
    d.update(statuswordBits(State::SwitchOnDisabled), 0.0);
    d.update(statuswordBits(State::ReadyToSwitchOn), 0.4);
    d.update(statuswordBits(State::SwitchedOn), 0.8);
    d.update(statuswordBits(State::SwitchedOn), 1.2);
    EXPECT_FALSE(d.timedOut());
    d.update(statuswordBits(State::SwitchedOn), 1.31);
    EXPECT_TRUE(d.timedOut());
    EXPECT_EQ(d.stuckIn(), State::SwitchedOn);
}

TEST(Cia402Driver, FaultResetMakesARisingEdgeEveryOtherCycle) {
    Driver d(0.5);
    d.setTarget(Target::ReadyToSwitchOn, 0.0);
    const std::uint16_t fault = statuswordBits(State::Fault);
    EXPECT_EQ(d.update(fault, 0.000), kFaultReset);
    EXPECT_EQ(d.update(fault, 0.001), kDisableVoltage);
    EXPECT_EQ(d.update(fault, 0.002), kFaultReset);
    EXPECT_EQ(d.update(statuswordBits(State::SwitchOnDisabled), 0.003), kShutdown);
}

TEST(Cia402Driver, NoFaultResetWhenTheTargetIsUnpowered) {
    Driver d(0.5);
    d.setTarget(Target::SwitchOnDisabled, 0.0);
    EXPECT_EQ(d.update(statuswordBits(State::Fault), 0.0), kDisableVoltage);
    EXPECT_TRUE(d.reached());  // a faulted drive is as safe as a disabled one
}

TEST(Cia402Device, FollowsTheControlwordsOfEveryTransition) {
    Device dev;
    EXPECT_EQ(dev.state(), State::NotReadyToSwitchOn);
    dev.powerUp();
    EXPECT_EQ(dev.state(), State::SwitchOnDisabled);
    dev.onControlword(kShutdown);
    EXPECT_EQ(dev.state(), State::ReadyToSwitchOn);
    dev.onControlword(kSwitchOn);
    EXPECT_EQ(dev.state(), State::SwitchedOn);
    dev.onControlword(kEnableOperation);
    EXPECT_EQ(dev.state(), State::OperationEnabled);
    EXPECT_TRUE(dev.torqueEnabled());
    dev.onControlword(kSwitchOn);  // disable operation
    EXPECT_EQ(dev.state(), State::SwitchedOn);
    dev.onControlword(kEnableOperation);
    dev.onControlword(kShutdown);
    EXPECT_EQ(dev.state(), State::ReadyToSwitchOn);
    dev.onControlword(kDisableVoltage);
    EXPECT_EQ(dev.state(), State::SwitchOnDisabled);
}

TEST(Cia402Device, QuickStopAndFaultReset) {
    Device dev;
    dev.powerUp();
    for (std::uint16_t cw : {kShutdown, kSwitchOn, kEnableOperation}) dev.onControlword(cw);
    dev.onControlword(kQuickStop);
    EXPECT_EQ(dev.state(), State::QuickStopActive);
    EXPECT_FALSE(dev.torqueEnabled());
    dev.onControlword(kDisableVoltage);
    EXPECT_EQ(dev.state(), State::SwitchOnDisabled);
    dev.raiseFault();
    EXPECT_EQ(dev.state(), State::Fault);
    dev.onControlword(kShutdown);  // ignored in Fault
    EXPECT_EQ(dev.state(), State::Fault);
    dev.onControlword(kFaultReset);
    EXPECT_EQ(dev.state(), State::SwitchOnDisabled);
    dev.raiseFault();
    dev.onControlword(kFaultReset);  // bit 7 still high: no edge
    EXPECT_EQ(dev.state(), State::Fault);
}

}  // namespace
}  // namespace exo::hal::cia402
