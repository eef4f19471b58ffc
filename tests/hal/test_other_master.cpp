// One master per bus, on the wire: configure() listens for two master heartbeat periods
// before it sends anything and refuses when another master's SYNC, heartbeat or RPDOs
// to our drives are on the bus. The virtual bus runs on a ManualClock: the listening
// takes its time on that clock, nothing waits for real time.
#include <gtest/gtest.h>

#include <string>

#include "hal/can_exo.h"
#include "hal/canopen/other_master.h"
#include "hal/clock/manual_clock.h"
#include "hal/epos2/emulated_drives.h"
#include "scripted_peer.h"

namespace exo::hal {
namespace {

using test::frameOf;

constexpr double kDt = 0.001;

class OtherMaster : public ::testing::Test {
  protected:
    // The other master's frame on the bus, then our configure(); its error, or "".
    std::string configureAfter(const CanFrame& foreign) {
        other.send(foreign);
        try {
            exo.configure();
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "";
    }
    // Frames our master's endpoint sent.
    std::uint64_t sentByUs() { return drives.masterBus().counters().sent; }

    ManualClock clock{10.0};
    DriveConfig config = driveConfigFor(PlantParams{});
    EmulatedDrives drives{PlantParams{}, parseSubject("s2"), kDt, 1, Vec2(0.2, 0.8), config,
                          &clock};
    VirtualCanEndpoint& other = drives.network().addEndpoint();
    test::ScriptedPeer listener{drives.network()};
    CanExo exo{drives.masterBus(), config, kDt, "vcan9"};
};

// verifies: RC-23
TEST_F(OtherMaster, ASyncFromAnotherMasterIsRefusedBeforeAnythingIsSent) {
    const std::string why = configureAfter(frameOf(0x080, {}));
    EXPECT_NE(why.find("another CANopen master is active: SYNC frames from another master on "
                       "vcan9 (heard 0 ms into 20 ms of listening); nothing was sent"),
              std::string::npos)
        << why;
    EXPECT_EQ(exo.state(), HardwareState::Unconfigured);
    EXPECT_EQ(sentByUs(), 0u) << "the refused master sent frames";
}

// verifies: RC-23
TEST_F(OtherMaster, AnotherMastersHeartbeatIsRefused) {
    const std::string why = configureAfter(frameOf(0x77F, {0x05}));
    EXPECT_NE(why.find("heartbeats of master node 127 from another master on vcan9"),
              std::string::npos)
        << why;
    EXPECT_EQ(sentByUs(), 0u);
}

// verifies: RC-23
TEST_F(OtherMaster, RpdosToOurDrivesAreRefused) {
    const std::string why = configureAfter(frameOf(0x202, {0x0F, 0, 0x10, 0}));
    EXPECT_NE(why.find("RPDOs to our drive node 2 from another master on vcan9"), std::string::npos)
        << why;
    EXPECT_EQ(sentByUs(), 0u);
}

// A master that stopped before we listened left frames in our queue; it is no master now.
// verifies: RC-23
TEST_F(OtherMaster, FramesQueuedBeforeTheListeningAreNotCounted) {
    other.send(frameOf(0x080, {}));
    clock.advance(0.001);
    ASSERT_NO_THROW(exo.configure());
    EXPECT_EQ(exo.state(), HardwareState::Configured);
}

// The set-up's first frame goes out two master heartbeat periods after configure() began.
// master: frames take their bit time on the wire: times measured on the bus clock move by it
// verifies: RC-23
TEST_F(OtherMaster, TheSetUpWaitsTwoMasterHeartbeatPeriodsOfTheBusClock) {
    exo.configure();
    drives.network().pump();
    const CanFrame* first = nullptr;  // the NMT enter-pre-operational
    for (const CanFrame& f : listener.received) {
        if (f.id == 0x000 && first == nullptr) first = &f;
    }
    ASSERT_NE(first, nullptr);
    EXPECT_NEAR(first->timestamp, 10.0 + 2 * config.master_heartbeat_ms * 1e-3, 1e-12);
}

// Another master's own set-up: it is silent between that and its first SYNC.
// verifies: RC-23
TEST_F(OtherMaster, AnotherMastersSetUpIsRefused) {
    const std::string sdo = configureAfter(frameOf(0x601, {0x40, 0x00, 0x10, 0, 0, 0, 0, 0}));
    EXPECT_NE(sdo.find("SDO requests to our drive node 1 (a set-up or a tool) from another "
                       "master on vcan9"),
              std::string::npos)
        << sdo;
    const std::string nmt = configureAfter(frameOf(0x000, {0x80, 0x00}));
    EXPECT_NE(nmt.find("NMT commands to all nodes from another master"), std::string::npos) << nmt;
    EXPECT_EQ(sentByUs(), 0u);
}

// verifies: RC-23
TEST(OtherMasterFrames, OnlyAMastersFramesCount) {
    const std::array<int, 2> drives = {1, 2};
    auto sign = [&](CanFrame f) {
        int node = -1;
        const canopen::OtherMasterSign s = canopen::otherMasterSign(f, 127, drives, node);
        return std::to_string(static_cast<int>(s)) + "/" + std::to_string(node);
    };
    using S = canopen::OtherMasterSign;
    auto is = [](S s, int node) {
        return std::to_string(static_cast<int>(s)) + "/" + std::to_string(node);
    };
    EXPECT_EQ(sign(frameOf(0x080, {})), is(S::Sync, 0));
    EXPECT_EQ(sign(frameOf(0x77F, {0x05})), is(S::MasterHeartbeat, 0));
    for (std::uint32_t id : {0x201u, 0x301u, 0x401u, 0x501u}) {
        EXPECT_EQ(sign(frameOf(id, {0, 0})), is(S::Rpdo, 1)) << std::hex << id;
    }
    EXPECT_EQ(sign(frameOf(0x502, {0, 0})), is(S::Rpdo, 2));
    EXPECT_EQ(sign(frameOf(0x602, {0x40, 0, 0x10, 0, 0, 0, 0, 0})), is(S::SdoRequest, 2));
    EXPECT_EQ(sign(frameOf(0x000, {0x01, 0x02})), is(S::NmtCommand, 2));
    EXPECT_EQ(sign(frameOf(0x000, {0x01, 0x00})), is(S::NmtCommand, 0));
    // Our drives' own traffic; other nodes' RPDOs, SDO, NMT and heartbeats.
    for (std::uint32_t id :
         {0x181u, 0x281u, 0x182u, 0x081u, 0x581u, 0x701u, 0x702u, 0x203u, 0x603u, 0x77Eu}) {
        EXPECT_EQ(sign(frameOf(id, {0})), is(S::None, 0)) << std::hex << id;
    }
    EXPECT_EQ(sign(frameOf(0x000, {0x01, 0x05})), is(S::None, 0)) << "NMT for node 5";
    CanFrame extended = frameOf(0x080, {});
    extended.extended = true;
    EXPECT_EQ(sign(extended), is(S::None, 0));
    CanFrame error = frameOf(0x080, {});
    error.error = true;
    EXPECT_EQ(sign(error), is(S::None, 0));
}

// The first sign refuses at once, and the refusal says when it was heard.
// master: frames take their bit time on the wire: times measured on the bus clock move by it (the
// SYNC is heard at its last bit)
TEST(OtherMasterFrames, TheListeningEndsAtTheFirstSign) {
    ManualClock clock(3.0);
    VirtualCanNetwork net(clock);
    VirtualCanEndpoint& us = net.addEndpoint();
    VirtualCanEndpoint& other = net.addEndpoint();
    other.send(frameOf(0x080, {}));
    const canopen::OtherMasterSeen seen =
        canopen::listenForOtherMaster(us, 0.02, 127, {1, 2}, "vcan9");
    EXPECT_EQ(seen.sign, canopen::OtherMasterSign::Sync);
    EXPECT_EQ(clock.now(), 3.0) << "listened on after the SYNC";
    EXPECT_EQ(canopen::describeOtherMaster(seen, 127, 0.02, "vcan9"),
              "SYNC frames from another master on vcan9 (heard 0 ms into 20 ms of listening)");
    // All quiet: the whole window on the bus clock.
    EXPECT_FALSE(canopen::listenForOtherMaster(us, 0.02, 127, {1, 2}, "vcan9").seen());
    EXPECT_NEAR(clock.now(), 3.02, 1e-12);
}

}  // namespace
}  // namespace exo::hal
