#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/config/session_config.h"
#include "core/config/yaml_fields.h"
#include "core/runtime/safety_supervisor.h"

namespace exo {
namespace {

SafetyLimits limits() {
    SafetyLimits l;
    l.range_of_motion = PlantParams{}.limits;
    l.saturation_cycles_limit = 3;
    l.watchdog_enabled = true;
    return l;
}

CycleSignals nominal() {
    CycleSignals s;
    s.t = 1.0;
    s.q = Vec2(0.3, 0.8);
    s.q_des = Vec2(0.31, 0.8);
    s.u_cmd = Vec2(5.0, 3.0);
    return s;
}

EventCode tripOf(SafetySupervisor& sup, const CycleSignals& s) {
    const auto e = sup.check(s);
    return e ? e->code : EventCode::StateChanged;
}

}  // namespace

TEST(SafetySupervisor, NominalCyclePasses) {
    SafetySupervisor sup(limits(), Vec2(40.0, 25.0));
    EXPECT_FALSE(sup.check(nominal()).has_value());
}

// verifies: RC-1 RC-2 RC-3 RC-5 RC-14
TEST(SafetySupervisor, EachLimitTripsWithItsCodeAndValues) {
    SafetySupervisor sup(limits(), Vec2(40.0, 25.0));
    CycleSignals s = nominal();
    s.q[1] = 2.6;  // elbow max 2.4 + margin 0.1
    const auto position = sup.check(s);
    ASSERT_TRUE(position);
    EXPECT_EQ(position->code, EventCode::PositionLimit);
    EXPECT_EQ(position->joint, 1);
    EXPECT_DOUBLE_EQ(position->values[0], 2.6);
    EXPECT_DOUBLE_EQ(position->values[1], 2.5);
    EXPECT_NE(std::string(position->message.data()).find("joint 2 (elbow)"), std::string::npos);

    s = nominal();
    s.dq[0] = -3.0;
    EXPECT_EQ(tripOf(sup, s), EventCode::VelocityLimit);
    s = nominal();
    s.q_des[0] = s.q[0] + 0.7;
    EXPECT_EQ(tripOf(sup, s), EventCode::TrackingError);
    s = nominal();
    s.u_cmd[1] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(tripOf(sup, s), EventCode::NonFinite);
    s = nominal();
    HardwareFault fault;
    fault.code = FaultCode::HeartbeatLost;
    std::snprintf(fault.message.data(), fault.message.size(), "drive 1 heartbeat lost");
    s.hardware_fault = true;
    s.fault = &fault;
    const auto hw = sup.check(s);
    ASSERT_TRUE(hw);
    EXPECT_EQ(hw->code, EventCode::HardwareFault);
    EXPECT_NE(std::string(hw->message.data()).find("heartbeat lost"), std::string::npos);
    s = nominal();
    s.heartbeat_age = 0.6;
    EXPECT_EQ(tripOf(sup, s), EventCode::CommandWatchdog);
}

// verifies: RC-4
TEST(SafetySupervisor, SaturationIsCountedAndTripsOnlyWhenItPersists) {
    SafetySupervisor sup(limits(), Vec2(40.0, 25.0));
    CycleSignals s = nominal();
    s.u_cmd[0] = 50.0;
    for (int k = 0; k < 3; ++k) EXPECT_FALSE(sup.check(s).has_value());
    EXPECT_EQ(sup.saturatedCycles(), 3);
    EXPECT_FALSE(sup.check(nominal()).has_value());  // the run is broken
    for (int k = 0; k < 3; ++k) EXPECT_FALSE(sup.check(s).has_value());
    EXPECT_EQ(tripOf(sup, s), EventCode::TorqueSaturation);
    EXPECT_EQ(sup.saturatedCycles(), 7);
}

}  // namespace exo

namespace exo {

TEST(SessionConfig, DefaultYamlHoldsTheBuiltInSessionDefaults) {
    const auto rom = PlantParams{}.limits;
    const SessionParams from_file =
        loadSessionParams(std::string(EXOREHAB_RESOURCE_DIR) + "/config/default.yaml", 0.001, rom);
    SessionParams built_in;
    built_in.safety.range_of_motion = rom;
    EXPECT_EQ(from_file.pause_ramp_time, built_in.pause_ramp_time);
    EXPECT_EQ(from_file.return_speed, built_in.return_speed);
    EXPECT_EQ(from_file.rest_hold_time, built_in.rest_hold_time);
    EXPECT_EQ(from_file.telemetry_capacity, built_in.telemetry_capacity);
    EXPECT_EQ(from_file.event_capacity, built_in.event_capacity);
    EXPECT_EQ(from_file.safety.position_margin, built_in.safety.position_margin);
    EXPECT_EQ(from_file.safety.velocity_limit, built_in.safety.velocity_limit);
    EXPECT_EQ(from_file.safety.tracking_error_limit, built_in.safety.tracking_error_limit);
    EXPECT_EQ(from_file.safety.saturation_cycles_limit, built_in.safety.saturation_cycles_limit);
    EXPECT_EQ(from_file.safety.stall_warning, built_in.safety.stall_warning);
    EXPECT_EQ(from_file.safety.max_control_gap, built_in.safety.max_control_gap);
    EXPECT_EQ(from_file.safety.max_missed_share, built_in.safety.max_missed_share);
    EXPECT_EQ(from_file.approach.enabled, built_in.approach.enabled);
    EXPECT_EQ(from_file.approach.speed, built_in.approach.speed);
    EXPECT_EQ(from_file.approach.min_time, built_in.approach.min_time);
    EXPECT_EQ(from_file.safety.watchdog_timeout, built_in.safety.watchdog_timeout);
}

// verifies: RC-39
TEST(SessionConfig, BadSafetyValuesAreClearErrors) {
    SessionParams p;
    p.safety.range_of_motion = PlantParams{}.limits;
    try {
        applySessionConfig(YAML::Load("safety: {tracking_error_limit: -1}"), "s.yaml", p);
        FAIL();
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("safety.tracking_error_limit"), std::string::npos);
    }
    EXPECT_THROW(applySessionConfig(YAML::Load("safety: {speed: 1}"), "s.yaml", p), ConfigError);
}

}  // namespace exo
