// Timing faults of a paced session, with the real-time thread held on purpose (the
// `stall:MS@S` injection) or by hardware that keeps it late: one stall is one warning, a
// long gap the smooth stop, a second long gap or a lost rate the safe state. Paced by the
// wall clock, so each test takes a few seconds of real time.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "runtime_test_support.h"

namespace exo {
namespace {

SessionParams pacedParams() {
    SessionParams p = test::defaultSessionParams();
    p.realtime = true;
    p.pause_ramp_time = 0.3;
    p.rest_hold_time = 0.1;
    return p;
}

// The gap tests judge the gaps alone: a loaded test machine misses a fifth of its 1 ms
// deadlines by itself (seen at a load of 8 on 2 cores), which is the rate test's subject.
SessionParams gapParams() {
    SessionParams p = pacedParams();
    p.safety.max_missed_share = 0.95;
    return p;
}

InjectionPlan stalls(std::initializer_list<std::pair<double, double>> at_and_ms) {
    InjectionPlan plan;
    for (const auto& [t, ms] : at_and_ms) {
        Injection& inj = plan.items[plan.count++];
        inj.time = t;
        inj.kind = Injection::Kind::Stall;
        inj.hold_s = ms * 1e-3;
    }
    return plan;
}

long countEvents(const std::vector<SessionEvent>& events, EventCode code, double at_least = 0.0) {
    return std::count_if(events.begin(), events.end(), [&](const SessionEvent& e) {
        return e.code == code && e.values[0] >= at_least;
    });
}

// verifies: RC-12
TEST(SessionTiming, AFifteenMillisecondStallIsOneWarningAndTheSessionCompletes) {
    test::SessionRig rig(gapParams(), 1.0, stalls({{0.5, 15.0}}));
    rig.loop.prepare();
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    const auto events = rig.drainEvents();
    EXPECT_EQ(r.final_state, SessionState::Completed) << r.abort_event.message.data();
    // The held one is one warning; a loaded machine may add stalls of its own elsewhere
    // (seen: a second one over 15 ms with the whole suite running at -j2).
    const long held = std::count_if(events.begin(), events.end(), [](const SessionEvent& e) {
        return e.code == EventCode::ControlStall && e.values[0] >= 0.015 &&
               std::abs(e.t - 0.5) < 0.1;
    });
    EXPECT_EQ(held, 1);
    EXPECT_EQ(countEvents(events, EventCode::ControlGap), 0);
    EXPECT_GE(r.control_timing.stalls, 1u);
    EXPECT_GE(r.control_timing.longest_gap_s, 0.015);
}

// True when the machine itself held the loop a second time during the smooth stop (seen on a
// loaded CI machine: 42 ms): the safe state then, rightly (the next test), and nothing left to
// judge of the smooth stop's return.
bool heldAgainByTheMachine(const SessionResult& r) {
    return r.final_state == SessionState::Aborted && r.abort_event.code == EventCode::ControlGap &&
           std::string(r.abort_event.message.data()).find("again during the smooth stop") !=
               std::string::npos;
}

// verifies: RC-12
TEST(SessionTiming, AThirtyMillisecondGapEndsTheExerciseWithTheSmoothStop) {
    const SessionParams p = gapParams();
    for (int attempt = 1; attempt <= 3; ++attempt) {
        test::SessionRig rig(p, 1.0, stalls({{0.5, 30.0}}));
        rig.loop.prepare();
        rig.loop.run();
        const SessionResult r = rig.loop.result();
        if (heldAgainByTheMachine(r)) continue;  // the machine's stall, not the one injected
        ASSERT_EQ(r.final_state, SessionState::EndedEarly) << r.abort_event.message.data();
        EXPECT_TRUE(r.ended_early);
        EXPECT_FALSE(r.aborted);
        EXPECT_EQ(r.fault_event.code, EventCode::ControlGap);
        const std::string why = r.fault_event.message.data();
        EXPECT_NE(why.find("timing: the control loop was held for 3"), std::string::npos) << why;
        EXPECT_NE(why.find("(limit 25 ms)"), std::string::npos) << why;
        EXPECT_GE(r.fault_event.values[0], 0.030);
        // From the gap on: slowing to a hold and the return, never faster than the return's
        // limit.
        double fastest = 0.0;
        for (const TelemetrySample& s : rig.drainTelemetry()) {
            if (s.t > r.fault_event.t) fastest = std::max(fastest, s.dq_des.cwiseAbs().maxCoeff());
        }
        EXPECT_LE(fastest, p.return_speed + 1e-9);
        EXPECT_GE(rig.hw.safe_state_at_read, 0);
        EXPECT_EQ(rig.hw.safe_code, FaultCode::None);  // back at rest, not braked by a fault
        return;
    }
    GTEST_SKIP() << "this machine held the control loop again by itself during each of three "
                    "smooth stops: the return to rest could not be judged here";
}

// verifies: RC-12
TEST(SessionTiming, ASecondLongGapDuringTheStopIsTheSafeState) {
    test::SessionRig rig(gapParams(), 1.0, stalls({{0.5, 30.0}, {1.0, 30.0}}));
    rig.loop.prepare();
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    ASSERT_EQ(r.final_state, SessionState::Aborted);
    EXPECT_EQ(r.abort_event.code, EventCode::ControlGap);
    EXPECT_NE(std::string(r.abort_event.message.data()).find("again during the smooth stop"),
              std::string::npos);
    EXPECT_GE(r.abort_event.t, 1.0);
    EXPECT_EQ(rig.hw.safe_code, FaultCode::SafetyTrip);
}

// Hardware whose read keeps the thread 3 ms every third cycle, a 3 ms stall every 5 ms: no
// gap reaches the warning, but the loop keeps only 2 deadlines in 5.
class LateExo final : public ExoHardware {
  public:
    void configure() override { inner.configure(); }
    void activate() override { inner.activate(); }
    void deactivate() noexcept override { inner.deactivate(); }
    HardwareState state() const noexcept override { return inner.state(); }
    const HardwareFault& fault() const noexcept override { return inner.fault(); }
    HwStatus read(HardwareReading& out) noexcept override {
        if (inner.state() == HardwareState::Active && ++reads % 3 == 0) {
            const double until = monotonicSeconds() + 0.003;
            while (monotonicSeconds() < until) {
            }
        }
        return inner.read(out);
    }
    HwStatus write(const Vec2& torque) noexcept override { return inner.write(torque); }
    void enterSafeState(FaultCode code, const char* reason) noexcept override {
        inner.enterSafeState(code, reason);
    }
    Vec2 torqueLimits() const noexcept override { return inner.torqueLimits(); }
    void engageBrake() noexcept override { inner.engageBrake(); }
    double enableTimeLimit() const noexcept override { return inner.enableTimeLimit(); }
    double brakeEngageDelay() const noexcept override { return inner.brakeEngageDelay(); }

    test::RecordingExo inner;
    long reads = 0;
};

// verifies: RC-12
TEST(SessionTiming, RepeatedShortStallsLoseTheRateAndReachTheSafeState) {
    const SessionParams p = pacedParams();
    LateExo hw;
    NnItsmController controller(NnItsmParams{});
    TelemetryRing telemetry(p.telemetry_capacity);
    EventRing events(p.event_capacity);
    CommandMailbox commands;
    SessionLoop loop(hw, controller, paperProtocol(), 5.0, p, telemetry, events, commands);
    loop.prepare();
    loop.run();
    const SessionResult r = loop.result();
    ASSERT_EQ(r.final_state, SessionState::Aborted);
    EXPECT_EQ(r.abort_event.code, EventCode::MissedDeadlines);
    EXPECT_GT(r.abort_event.values[0], p.safety.max_missed_share);
    EXPECT_LT(r.abort_event.t, 2.0);  // well before the exercise's end
}

}  // namespace
}  // namespace exo
