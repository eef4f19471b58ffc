// The drive emulator's bench log: the lines a test parses (tests/vm/guest_master_loss_test),
// and the torque logged at once when it stops, throttled while it only changes.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "hal/epos2/emulator_log.h"

namespace exo::hal {
namespace {

std::string contents(std::FILE* f) {
    std::fflush(f);
    std::rewind(f);
    std::string text;
    char buffer[256];
    while (std::fgets(buffer, sizeof buffer, f) != nullptr) text += buffer;
    return text;
}

TEST(EmulatorLog, WritesStatesHeartbeatsAndTheTorqueStop) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    {
        EmulatorLog log(f, 0.010);
        log.comment("bench on %s", "vcan0");
        log.onMasterHeartbeat(1, 10.25);
        log.noteTorque(Vec2(1.0, -0.5), 10.2500);
        log.noteTorque(Vec2(1.1, -0.5), 10.2550);  // changed, but within 10 ms: not logged
        log.noteTorque(Vec2(1.2, -0.5), 10.2601);  // 10 ms on: logged
        log.onStateChanged(1, cia402::State::OperationEnabled, cia402::State::Fault, 10.300001);
        log.noteTorque(Vec2(0.0, -0.5), 10.300002);  // the shoulder stops: at once
        log.noteTorque(Vec2(0.0, -0.5), 10.400);     // unchanged: not logged
    }
    EXPECT_EQ(contents(f),
              "# bench on vcan0\n"
              "t=10.250000 node=1 master-heartbeat\n"
              "t=10.250000 torque shoulder=1.0000 elbow=-0.5000\n"
              "t=10.260100 torque shoulder=1.2000 elbow=-0.5000\n"
              "t=10.300001 node=1 state=\"Fault\" from=\"Operation enabled\"\n"
              "t=10.300002 torque shoulder=0.0000 elbow=-0.5000\n");
    std::fclose(f);
}

}  // namespace
}  // namespace exo::hal
