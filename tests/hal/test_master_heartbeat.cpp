// The master's heartbeat and the drives' watch of it (issue 13): CanExo sends it from
// its cycle, configure() sets each drive's consumer (0x1016) and reads it back, a silent
// master faults the emulated drives at the consumer timeout and not before, and a master
// back from a stall finds them faulted and ends the session aborted with the reason.
// Deterministic: every clock here is a ManualClock the test moves.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/control/nn_itsm_controller.h"
#include "core/exercise/exercise.h"
#include "core/runtime/session_loop.h"
#include "hal/can_exo.h"
#include "hal/canopen/cob_id.h"
#include "hal/canopen/emcy.h"
#include "hal/canopen/nmt.h"
#include "hal/canopen/sdo_client.h"
#include "hal/canopen/sdo_server.h"
#include "hal/clock/manual_clock.h"
#include "hal/epos2/emulated_drives.h"
#include "hal/epos2/epos2_object_dictionary.h"
#include "hal/epos2/epos2_objects.h"
#include "hal/epos2/epos2_setup.h"

namespace exo::hal {
namespace {

constexpr double kDt = 0.001;
constexpr std::uint32_t kMasterHeartbeatId = 0x77F;  // 0x700 + the default node 127

DriveConfig config() { return driveConfigFor(PlantParams{}); }

// Everything the drives see and do, as a bench log would record it.
struct DriveLog final : Epos2Observer {
    struct Change {
        int node;
        cia402::State to;
        double time;
    };
    void onStateChanged(int node, cia402::State, cia402::State to, double time) noexcept override {
        changes.push_back({node, to, time});
    }
    void onMasterHeartbeat(int, double) noexcept override { ++heartbeats; }
    std::vector<Change> changes;
    int heartbeats = 0;
};

class MasterHeartbeat : public ::testing::Test {
  protected:
    void SetUp() override {
        listener.setFilters(&heartbeat_only, 1);
        exo.configure();
        exo.activate();
        start = clock.now();
    }
    // One control period on time: read, write, then the period passes.
    bool cycle() {
        const bool ok =
            exo.read(reading) == HwStatus::Ok && exo.write(Vec2(2.0, 1.0)) == HwStatus::Ok;
        clock.advance(kDt);
        return ok;
    }
    // The master's heartbeats that went out, by their time on the bus clock.
    std::vector<double> heartbeatTimes() {
        std::vector<double> times;
        CanFrame f;
        while (listener.receive(f, 0.0) == CanStatus::Ok) {
            EXPECT_EQ(f.dlc, 1);
            EXPECT_EQ(f.data[0], 0x05) << "the master says it is operational";
            times.push_back(f.timestamp);
        }
        return times;
    }
    std::string message() const { return exo.fault().message.data(); }

    ManualClock clock;
    EmulatedDrives drives{PlantParams{},  parseSubject("s2"), kDt,   1,
                          Vec2(0.2, 0.8), config(),           &clock};
    VirtualCanEndpoint& listener = drives.network().addEndpoint();
    const CanFilter heartbeat_only{kMasterHeartbeatId, 0x7FF};
    CanExo exo{drives.masterBus(), config(), kDt};
    HardwareReading reading;
    double start = 0.0;  // s, bus clock: the set-up's end (it listened for another master)
};

// verifies: RC-21
TEST_F(MasterHeartbeat, ConfigureSetsEachDrivesConsumerAndItReadsBack) {
    for (int j = 0; j < kJoints; ++j) {
        canopen::SdoClient sdo(drives.masterBus(), config().joints[j].node_id);
        EXPECT_EQ(sdo.readUnsigned(epos2::kConsumerHeartbeat, 1, 4), 0x007F0032u)
            << "node 127, 50 ms";
    }
    EXPECT_EQ(epos2::consumerHeartbeatEntry(127, 50), 0x007F0032u);
}

// master: frames take their bit time on the wire: times measured on the bus clock move by it (a
// cycle is the test's 1 ms plus the TPDO wait)
// verifies: RC-21
TEST_F(MasterHeartbeat, IsProducedEveryPeriodFromTheCycleOnceEnabled) {
    EXPECT_TRUE(heartbeatTimes().empty()) << "none before the session's first cycle";
    const double first = clock.now();
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(cycle()) << message();
    const std::vector<double> times = heartbeatTimes();
    ASSERT_EQ(times.size(), 10u);
    for (std::size_t i = 0; i < times.size(); ++i) {
        EXPECT_NEAR(times[i], first + 0.010 * static_cast<double>(i), 1e-9) << "heartbeat " << i;
    }
    EXPECT_TRUE(drives.drive(0).watchingMaster());
    EXPECT_TRUE(drives.drive(1).watchingMaster());
    // A loop that stops cycling stops the heartbeat, however long the clock runs.
    clock.advance(1.0);
    EXPECT_TRUE(heartbeatTimes().empty());
}

// master: frames take their bit time on the wire: times measured on the bus clock move by it (the
// cycles are longer than 1 ms; the EMCYs arrive their bits after the timeout, not at the poll at
// it)
// verifies: RC-21
TEST_F(MasterHeartbeat, ASilentMasterFaultsTheDrivesAtTheTimeoutAndNotBefore) {
    DriveLog log;
    for (int j = 0; j < kJoints; ++j) drives.drive(j).setObserver(&log);
    for (int k = 0; k < 95; ++k) ASSERT_TRUE(cycle()) << message();
    ASSERT_GT(log.heartbeats, 0);
    const double last = drives.drive(0).lastMasterHeartbeat();
    EXPECT_NEAR(last, drives.drive(1).lastMasterHeartbeat(), 1e-12);
    EXPECT_NEAR(last, start + 0.090, 1e-9) << "the cycle at 90 ms sent the last one";
    // The master falls silent (killed); the drives run on, checking every millisecond.
    auto checkAt = [&](double t) {
        clock.advanceTo(t);
        for (int j = 0; j < kJoints; ++j) drives.drive(j).checkTimeouts();
    };
    for (double t = clock.now(); t < last + 0.0495; t += 0.0005) {
        checkAt(t);
        for (int j = 0; j < kJoints; ++j) {
            ASSERT_EQ(drives.drive(j).state(), cia402::State::OperationEnabled)
                << "drive " << j << " faulted before the timeout, at " << (t - last) * 1e3 << " ms";
        }
    }
    EXPECT_TRUE(log.changes.empty());
    checkAt(last + 0.050);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(drives.drive(j).state(), cia402::State::Fault) << "drive " << j;
        EXPECT_EQ(drives.plant().appliedCurrent(j), 0.0) << "drive " << j << ": current on";
        EXPECT_FALSE(drives.drive(j).watchingMaster());
    }
    // Quick stop first, then Fault, both at the timeout, on each drive.
    ASSERT_EQ(log.changes.size(), 4u);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(log.changes[2 * j].node, j + 1);
        EXPECT_EQ(log.changes[2 * j].to, cia402::State::QuickStopActive);
        EXPECT_EQ(log.changes[2 * j + 1].to, cia402::State::Fault);
        EXPECT_NEAR(log.changes[2 * j + 1].time, last + 0.050, 1e-9);
    }
    // Each drive said why: EMCY 0x8130, communication error in the error register.
    int emcy = 0;
    CanFrame f;
    while (drives.masterBus().receive(f, 0.0) == CanStatus::Ok) {
        if (canopen::functionOf(f.id) != canopen::kEmcyBase || f.id == canopen::kSyncId) continue;
        const auto m = canopen::decodeEmcy(f);
        ASSERT_TRUE(m);
        EXPECT_EQ(m->error_code, canopen::kEmcyHeartbeatError);
        EXPECT_EQ(m->error_register & 0x11, 0x11);
        ++emcy;
    }
    EXPECT_EQ(emcy, 2);
}

// verifies: RC-21
TEST_F(MasterHeartbeat, AMasterBackFromAStallFindsTheDrivesFaultedWithTheReason) {
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(cycle()) << message();
    clock.advance(0.100);  // the loop stalls, longer than the drives' 50 ms
    ASSERT_EQ(exo.read(reading), HwStatus::Fault);
    EXPECT_EQ(exo.fault().code, FaultCode::DriveEmergency);
    EXPECT_EQ(exo.fault().joint, 0);
    EXPECT_EQ(message(),
              "drive shoulder (node 1) faulted: heartbeat of the master lost (EMCY 0x8130)");
    for (int j = 0; j < kJoints; ++j) EXPECT_EQ(drives.drive(j).state(), cia402::State::Fault);
    // The next session's set-up resets the drives' faults; they watch the master again.
    exo.configure();
    exo.activate();
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(cycle()) << "cycle " << k << ": " << message();
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(drives.drive(j).state(), cia402::State::OperationEnabled);
        EXPECT_TRUE(drives.drive(j).watchingMaster());
    }
}

// A session killed while driving, and the next one started at once (the VM test does
// this): its set-up ends within the dead master's timeout, and its loop's first cycle comes
// after it. The drives watch the new master from its own first heartbeat, so the dead one's
// silence does not fault them under the new session.
// verifies: RC-21
TEST_F(MasterHeartbeat, ANewMasterJustAfterADeadOneIsWatchedFromItsOwnFirstHeartbeat) {
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(cycle()) << message();
    const double last = drives.drive(0).lastMasterHeartbeat();
    CanExo next{drives.masterBus(), config(), kDt};
    next.configure();
    next.activate();
    ASSERT_LT(clock.now() - last, 0.050) << "the set-up must end inside the dead master's watch";
    clock.advanceTo(last + 0.070);  // the new loop's thread starts late
    for (int k = 0; k < 100; ++k) {
        ASSERT_TRUE(next.read(reading) == HwStatus::Ok &&
                    next.write(Vec2(2.0, 1.0)) == HwStatus::Ok)
            << "cycle " << k << ": " << next.fault().message.data();
        clock.advance(kDt);
    }
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(drives.drive(j).state(), cia402::State::OperationEnabled) << "drive " << j;
        EXPECT_TRUE(drives.drive(j).watchingMaster()) << "drive " << j;
    }
}

// verifies: RC-21
TEST_F(MasterHeartbeat, AStallShorterThanTheTimeoutIsNoFault) {
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(cycle()) << message();
    clock.advance(0.025);  // + the 10 ms since the last heartbeat: 35 ms < 50 ms
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(cycle()) << "cycle " << k << ": " << message();
    EXPECT_EQ(drives.drive(0).state(), cia402::State::OperationEnabled);
}

// A drive heartbeat sent just before the drive handled NMT start still says
// pre-operational: no fault within one producer period of the start, a fault after it.
// master: the drives' heartbeats leave at their own times (timers on the bus clock): a pre-
// operational one can come later than one producer period after NMT start
TEST_F(MasterHeartbeat, APreOperationalHeartbeatInFlightAtTheStartIsNoFault) {
    VirtualCanEndpoint& stranger = drives.network().addEndpoint();
    const CanFrame pre_operational =
        canopen::makeHeartbeatFrame(1, canopen::NmtState::PreOperational);
    stranger.send(pre_operational);
    ASSERT_TRUE(cycle()) << message();
    clock.advance(0.010);
    stranger.send(pre_operational);
    EXPECT_FALSE(cycle());
    EXPECT_EQ(exo.fault().code, FaultCode::Communication);
    EXPECT_EQ(message(), "drive shoulder (node 1): NMT state pre-operational");
}

// The supervised loop: a stall mid-session ends it aborted with the reason in words.
// verifies: RC-21
TEST(MasterHeartbeatSession, AStalledLoopEndsTheSessionAbortedWithTheReason) {
    ManualClock clock;
    const Exercise exercise = paperProtocol();
    EmulatedDrives drives(PlantParams{}, parseSubject("s2"), kDt, 1, startPosition(exercise),
                          config(), &clock);
    CanExo exo(drives.masterBus(), config(), kDt);
    NnItsmController controller{NnItsmParams{}};
    SessionParams params;
    params.period = kDt;
    params.safety.range_of_motion = PlantParams{}.limits;
    TelemetryRing telemetry(1 << 12);
    EventRing events(256);
    CommandMailbox commands;
    SessionLoop loop(exo, controller, exercise, 2.0, params, telemetry, events, commands);
    loop.prepare();
    long k = 0;
    for (; k < 2000; ++k) {
        if (k == 500) clock.advance(0.080);  // the real-time thread stalls 80 ms
        if (!loop.cycle()) break;
        clock.advance(kDt);
        TelemetrySample s;
        while (telemetry.pop(s)) {
        }
    }
    EXPECT_EQ(k, 500) << "the session went on after the stall";
    const SessionResult r = loop.result();
    EXPECT_EQ(r.final_state, SessionState::Aborted);
    ASSERT_TRUE(r.aborted);
    EXPECT_STREQ(r.abort_event.message.data(),
                 "hardware: drive shoulder (node 1) faulted: heartbeat of the master lost (EMCY "
                 "0x8130)");
}

// A drive that takes the consumer entry but does not keep it is refused at set-up.
class ForgetfulDrive final : public CanResponder, public canopen::ObjectAccess {
  public:
    explicit ForgetfulDrive(VirtualCanNetwork& net)
        : bus_(net.addEndpoint()), od_(1), server_(1, *this) {
        net.attachResponder(bus_, *this);
    }
    std::uint32_t read(std::uint16_t index, std::uint8_t sub, std::uint8_t* bytes,
                       int& size) noexcept override {
        return od_.read(index, sub, bytes, size);
    }
    std::uint32_t write(std::uint16_t index, std::uint8_t sub, const std::uint8_t* bytes,
                        int size) noexcept override {
        if (index == epos2::kConsumerHeartbeat) return 0;  // "accepted", then forgotten
        return od_.write(index, sub, bytes, size);
    }
    bool serviceOneFrame() noexcept override {
        CanFrame f;
        if (bus_.receive(f, 0.0) != CanStatus::Ok) return false;
        CanFrame response;
        if (server_.handle(f, response)) bus_.send(response);
        return true;
    }

  private:
    VirtualCanEndpoint& bus_;
    epos2::Epos2ObjectDictionary od_;
    canopen::SdoServer server_;
};

// verifies: RC-21
TEST(MasterHeartbeatSetup, ADriveThatDoesNotHoldTheConsumerIsRefused) {
    ManualClock clock;
    VirtualCanNetwork net(clock);
    VirtualCanEndpoint& master = net.addEndpoint();
    ForgetfulDrive drive(net);
    canopen::SdoClient sdo(master, 1);
    try {
        epos2::DriveSetup setup;
        setup.heartbeat = {10, 127, 50};
        epos2::configureDrive(sdo, setup);
        FAIL() << "accepted a drive that does not watch the master";
    } catch (const canopen::SdoError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("0x1016 sub 1 reads back 0x00000000"), std::string::npos) << what;
        EXPECT_NE(what.find("expected 0x007F0032 (the master, node 127, timeout 50 ms)"),
                  std::string::npos)
            << what;
    }
}

// verifies: RC-39
TEST(MasterHeartbeatConfig, BadValuesNameTheKey) {
    DriveConfig c = config();
    c.master_node_id = 2;
    EXPECT_THROW(c.validate(), std::invalid_argument) << "clashes with the elbow's node";
    c = config();
    c.master_heartbeat_timeout_ms = 10;
    try {
        c.validate();
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("master_heartbeat_timeout_ms (10) must exceed "
                                             "master_heartbeat_ms (10)"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace exo::hal
