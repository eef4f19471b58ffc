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

TEST_F(CanExoFixture, FramesSentAndReceivedGrowEveryCycle) {
    ASSERT_TRUE(cycle());
    const CanCounters before = exo.counters();
    for (int k = 0; k < 10; ++k) ASSERT_TRUE(cycle());
    const CanCounters after = exo.counters();
    // SYNC and two RPDOs out, the master's heartbeat every 10 ms; one TPDO per drive in
    // (compact), a heartbeat per drive every 10 ms.
    EXPECT_EQ(after.frames_sent - before.frames_sent, 31u);
    EXPECT_GE(after.frames_received - before.frames_received, 20u);
    EXPECT_LE(after.frames_received - before.frames_received, 24u);
    EXPECT_EQ(after.wrong_length + after.unknown_frames + after.error_frames + after.queue_drops,
              0u);
}

TEST_F(CanExoFixture, ACorruptFrameRaisesWrongLengthAndUnknown) {
    ASSERT_TRUE(cycle());
    const std::uint64_t missed = exo.counters().missed_feedback;
    drives.inject(EmulatedFault::CorruptFrame, 0);
    ASSERT_TRUE(cycle());
    EXPECT_EQ(exo.counters().wrong_length, 1u);
    EXPECT_EQ(exo.counters().missed_feedback - missed, 1u);
    // The stray frame (TPDO4) loses arbitration to the TPDO1s and comes after the deadline: the
    // next cycle reads it.
    ASSERT_TRUE(cycle());
    EXPECT_EQ(exo.counters().unknown_frames, 1u);
    EXPECT_EQ(exo.counters().missed_feedback - missed, 1u);
}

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
    // A stalled loop's receive queue (512 frames) overflows: the frames it lost are counted.
    // Each frame takes its time on the wire (the flood about 30 ms, within the drives' 50 ms
    // watch of the master's heartbeat), and the wire's transmit queue holds 512 in all, so the
    // flood goes out in two batches.
    CanFrame noise;
    noise.id = 0x555;
    noise.dlc = 0;
    for (int k = 0; k < 400; ++k) ASSERT_EQ(stranger.send(noise), CanStatus::Ok);
    runBus(0.021);
    for (int k = 0; k < 150; ++k) ASSERT_EQ(stranger.send(noise), CanStatus::Ok);
    runBus(0.008);
    EXPECT_EQ(exo.read(reading), HwStatus::Ok) << exo.fault().message.data();
    EXPECT_GE(exo.counters().queue_drops, 550u - VirtualCanEndpoint::kQueueCapacity);
    EXPECT_EQ(exo.counters().queue_drops, drives.masterBus().counters().dropped);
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
    options.device.power_on_posture = Vec2(0.2, 0.8);
    options.drives = test::homedInPlaceConfig(options.device.power_on_posture);
    options.record_frames = true;
    options.ring_capacity = 8;  // nobody drains it: the recorder drops
    HardwareBackend b = makeHardwareBackend(options, plant, 0.001, 1, Vec2(0.2, 0.8));
    ASSERT_TRUE(b.can_counters);
    ASSERT_NE(b.can, nullptr);
    test::homeDrives(*b.can);
    if (HasFatalFailure()) return;
    b.hardware->activate();
    test::HeldArm arm(options.device.power_on_posture);
    HardwareReading reading;
    auto cycle = [&] {
        ASSERT_EQ(b.hardware->read(reading), HwStatus::Ok) << b.hardware->fault().message.data();
        ASSERT_EQ(b.hardware->write(arm.torque(reading, 0.001)), HwStatus::Ok);
    };
    while (reading.brake != BrakeState::Released) {
        cycle();
        if (HasFatalFailure()) return;
        ASSERT_LT(reading.time, b.hardware->enableTimeLimit());
    }
    const CanCounters before = b.can_counters();
    for (int k = 0; k < 20; ++k) {
        cycle();
        if (HasFatalFailure()) return;
    }
    CanCounters seen;
    std::thread reader([&] { seen = b.can_counters(); });  // another thread may read them
    reader.join();
    // 20 x (SYNC + 2 RPDOs) + 2 master heartbeats; a TPDO per drive and cycle (compact).
    EXPECT_EQ(seen.frames_sent - before.frames_sent, 62u);
    EXPECT_GE(seen.frames_received - before.frames_received, 40u);
    EXPECT_GT(seen.queue_drops, 0u);
    EXPECT_EQ(seen.queue_drops, b.frames->dropped());
}

}  // namespace
}  // namespace exo::hal
