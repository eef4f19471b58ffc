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

TEST_F(OtherMaster, ASyncFromAnotherMasterIsRefusedBeforeAnythingIsSent) {
    const std::string why = configureAfter(frameOf(0x080, {}));
    EXPECT_NE(why.find("another CANopen master is active: 1 SYNC frames from another master on "
                       "vcan9 in 20 ms"),
              std::string::npos)
        << why;
    EXPECT_EQ(exo.state(), HardwareState::Unconfigured);
    EXPECT_EQ(sentByUs(), 0u) << "the refused master sent frames";
}

TEST_F(OtherMaster, AnotherMastersHeartbeatIsRefused) {
    const std::string why = configureAfter(frameOf(0x77F, {0x05}));
    EXPECT_NE(why.find("1 heartbeats of master node 127 from another master on vcan9"),
              std::string::npos)
        << why;
    EXPECT_EQ(sentByUs(), 0u);
}

TEST_F(OtherMaster, RpdosToOurDrivesAreRefused) {
    const std::string why = configureAfter(frameOf(0x202, {0x0F, 0, 0x10, 0}));
    EXPECT_NE(why.find("1 RPDOs to our drives (the first to node 2)"), std::string::npos) << why;
    EXPECT_EQ(sentByUs(), 0u);
}

// A master that stopped before we listened left frames in our queue; it is no master now.
TEST_F(OtherMaster, FramesQueuedBeforeTheListeningAreNotCounted) {
    other.send(frameOf(0x080, {}));
    clock.advance(0.001);
    ASSERT_NO_THROW(exo.configure());
    EXPECT_EQ(exo.state(), HardwareState::Configured);
}

// The set-up's first frame goes out two master heartbeat periods after configure() began.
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

TEST(OtherMasterFrames, OnlyAMastersFramesCount) {
    const std::array<int, 2> drives = {1, 2};
    auto kind = [&](CanFrame f) {
        canopen::OtherMasterTraffic t;
        canopen::countOtherMasterFrame(f, 127, drives, t);
        return std::to_string(t.syncs) + std::to_string(t.master_heartbeats) +
               std::to_string(t.rpdos);
    };
    EXPECT_EQ(kind(frameOf(0x080, {})), "100");
    EXPECT_EQ(kind(frameOf(0x77F, {0x05})), "010");
    for (std::uint32_t id : {0x201u, 0x301u, 0x401u, 0x501u, 0x202u, 0x502u}) {
        EXPECT_EQ(kind(frameOf(id, {0, 0})), "001") << std::hex << id;
    }
    // Our drives' own traffic, other nodes' RPDOs, other nodes' heartbeats, NMT.
    for (std::uint32_t id :
         {0x181u, 0x281u, 0x182u, 0x081u, 0x581u, 0x701u, 0x702u, 0x203u, 0x77Eu, 0x000u}) {
        EXPECT_EQ(kind(frameOf(id, {0})), "000") << std::hex << id;
    }
    CanFrame extended = frameOf(0x080, {});
    extended.extended = true;
    EXPECT_EQ(kind(extended), "000");
    CanFrame error = frameOf(0x080, {});
    error.error = true;
    EXPECT_EQ(kind(error), "000");
}

}  // namespace
}  // namespace exo::hal
