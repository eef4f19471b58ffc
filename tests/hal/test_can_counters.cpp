// The CAN master's counters move with what happens on the bus, and reach
// HardwareBackend::can_counters (empty for the simulator).
#include <gtest/gtest.h>

#include <thread>

#include "can_exo_fixture.h"
#include "hal/canopen/cob_id.h"
#include "hal/hardware_backend.h"

namespace exo::hal {
namespace {

using test::CanExoFixture;

// master: the TPDOs now arrive 628 us after the SYNC (classic mapping, 1 Mbit/s, 150 us
// processing), past tpdo_wait_s = 0.5 ms, and can-emulated's clock jumps to the next period as the
// SYNC is sent, after read() took its time
TEST_F(CanExoFixture, FramesSentAndReceivedGrowEveryCycle) {
    ASSERT_TRUE(cycle());
    const CanCounters before = exo.counters();
    for (int k = 0; k < 10; ++k) ASSERT_TRUE(cycle());
    const CanCounters after = exo.counters();
    // SYNC and two RPDOs out, the master's heartbeat every 10 ms; two TPDOs per drive in,
    // a heartbeat per drive every 10 ms.
    EXPECT_EQ(after.frames_sent - before.frames_sent, 31u);
    EXPECT_GE(after.frames_received - before.frames_received, 40u);
    EXPECT_LE(after.frames_received - before.frames_received, 44u);
    EXPECT_EQ(after.wrong_length + after.unknown_frames + after.error_frames + after.queue_drops,
              0u);
}

// master: the TPDOs now arrive 628 us after the SYNC (classic mapping, 1 Mbit/s, 150 us
// processing), past tpdo_wait_s = 0.5 ms, and can-emulated's clock jumps to the next period as the
// SYNC is sent, after read() took its time
TEST_F(CanExoFixture, ACorruptFrameRaisesWrongLengthAndUnknown) {
    ASSERT_TRUE(cycle());
    drives.inject(EmulatedFault::CorruptFrame, 0);
    ASSERT_TRUE(cycle());
    EXPECT_EQ(exo.counters().wrong_length, 1u);
    EXPECT_EQ(exo.counters().unknown_frames, 1u);
    EXPECT_EQ(exo.counters().missed_feedback, 1u);
}

// master: the TPDOs now arrive 628 us after the SYNC (classic mapping, 1 Mbit/s, 150 us
// processing), past tpdo_wait_s = 0.5 ms, and can-emulated's clock jumps to the next period as the
// SYNC is sent, after read() took its time
TEST_F(CanExoFixture, ErrorFramesAndAFullReceiveQueueAreCounted) {
    VirtualCanEndpoint& stranger = drives.network().addEndpoint();
    ASSERT_TRUE(cycle());
    CanFrame error;
    error.error = true;
    error.id = 0x04;  // controller problem, not bus-off
    error.dlc = 8;
    stranger.send(error);
    ASSERT_TRUE(cycle());
    EXPECT_EQ(exo.counters().error_frames, 1u);
    CanFrame noise;
    noise.id = 0x555;
    noise.dlc = 1;
    const int flood = VirtualCanEndpoint::kQueueCapacity + 20;
    for (int k = 0; k < flood; ++k) stranger.send(noise);
    exo.read(reading);
    EXPECT_EQ(exo.counters().queue_drops, 20u);
}

TEST_F(CanExoFixture, ConfigureStartsTheCountsAgain) {
    for (int k = 0; k < 5; ++k) ASSERT_TRUE(cycle());
    exo.configure();
    EXPECT_EQ(exo.counters().frames_sent, 0u);
    EXPECT_EQ(exo.counters().frames_received, 0u);
}

TEST(BackendCounters, CanBackendsExposeTheirCountersTheSimulatorDoesNot) {
    PlantChoice plant;
    plant.subject = parseSubject("s2");
    HardwareBackendOptions options;
    EXPECT_FALSE(makeHardwareBackend(options, plant, 0.001, 1, Vec2(0.2, 0.8)).can_counters);

    options.name = "can-emulated";
    options.drives = driveConfigFor(plant.params);
    options.record_frames = true;
    options.ring_capacity = 8;  // nobody drains it: the recorder drops
    HardwareBackend b = makeHardwareBackend(options, plant, 0.001, 1, Vec2(0.2, 0.8));
    ASSERT_TRUE(b.can_counters);
    b.hardware->configure();
    b.hardware->activate();
    HardwareReading reading;
    for (int k = 0; k < 20; ++k) {
        ASSERT_EQ(b.hardware->read(reading), HwStatus::Ok);
        ASSERT_EQ(b.hardware->write(Vec2(1.0, 1.0)), HwStatus::Ok);
    }
    CanCounters seen;
    std::thread reader([&] { seen = b.can_counters(); });  // another thread may read them
    reader.join();
    EXPECT_EQ(seen.frames_sent, 62u);  // 20 x (SYNC + 2 RPDOs) + 2 master heartbeats
    EXPECT_GE(seen.frames_received, 80u);
    EXPECT_GT(seen.queue_drops, 0u);
    EXPECT_EQ(seen.queue_drops, b.frames->dropped());
}

}  // namespace
}  // namespace exo::hal
