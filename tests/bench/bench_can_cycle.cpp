// One CAN cycle over the virtual bus next to the controller step. Run:
//   build/tests/bench/exorehab_hal_bench --benchmark_repetitions=10
//       --benchmark_report_aggregates_only=true   (one command line)
// BM_CanCycleMaster: CanExo's read() + write(): SYNC out, four TPDOs in and decoded,
//   supervision, two RPDOs encoded and out, against canned drive answers (the master's
//   cost alone, as on a real bus).
// BM_CanCycleEmulated: the same with both emulated EPOS2 drives and the plant behind
//   the bus (what `--backend can-emulated` costs per step), the arm held where it is.
// Both home the drives in place and run the enable sequence (the brakes released) first.
// BM_ControllerStep: one adapting NN-ITSM step (the controller's cost per period).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "core/control/nn_itsm_controller.h"
#include "hal/can/virtual_can_bus.h"
#include "hal/can_exo.h"
#include "hal/canopen/cob_id.h"
#include "hal/canopen/nmt.h"
#include "hal/epos2/emulated_drives.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal {
namespace {

// Answers SYNC with fixed TPDOs of two enabled drives (and a heartbeat every 10th).
class CannedDrives final : public CanResponder {
  public:
    // `counts`: where the drives are (the master's last positions, so that nothing jumps).
    CannedDrives(VirtualCanNetwork& net, const DriveConfig& c,
                 const std::array<std::int32_t, kJoints>& counts)
        : bus_(net.addEndpoint()) {
        net.attachResponder(bus_, *this);
        for (int j = 0; j < kJoints; ++j) {
            const int node = c.joints[j].node_id;
            const std::uint32_t t1[] = {0x0637u | epos2::kStatusReferenced,
                                        canopen::asRaw(counts[j], 32)};
            const std::uint32_t t2[] = {canopen::asRaw(-150, 32), canopen::asRaw(800, 16)};
            tpdo_[2 * j] = epos2::kTpdo1Mapping.encode(canopen::tpdoId(0, node), t1);
            tpdo_[2 * j + 1] = epos2::kTpdo2Mapping.encode(canopen::tpdoId(1, node), t2);
            heartbeat_[j] = canopen::makeHeartbeatFrame(node, canopen::NmtState::Operational);
        }
    }
    bool serviceOneFrame() noexcept override {
        CanFrame f;
        if (bus_.receive(f, 0.0) != CanStatus::Ok) return false;
        if (f.id != canopen::kSyncId) return true;
        for (const CanFrame& t : tpdo_) bus_.send(t);
        if (syncs_++ % 10 == 0) {
            for (const CanFrame& h : heartbeat_) bus_.send(h);
        }
        return true;
    }

  private:
    VirtualCanEndpoint& bus_;
    std::array<CanFrame, 4> tpdo_{};
    std::array<CanFrame, kJoints> heartbeat_{};
    long syncs_ = 0;
};

// The drives count from 0 at power-on: homed where the arm is (method 35, as a jig holds it)
// before a session may configure; false when a homing did not end. `exo` is left Configured.
const Vec2 kPowerOn(0.2, 0.8);

DriveConfig homedInPlaceConfig() {
    DriveConfig c = driveConfigFor(PlantParams{});
    for (int j = 0; j < kJoints; ++j) {
        c.joints[j].homing_method = epos2::kHomingActualPosition;
        c.joints[j].home_angle = kPowerOn[j];
    }
    return c;
}

bool homeInPlace(CanExo& exo) {
    HardwareReading r;
    auto cycleUntil = [&](auto done) {
        for (int k = 0; k < 20000; ++k) {
            if (exo.read(r) == HwStatus::Fault) return false;
            if (done()) return true;
            exo.write(Vec2::Zero());
        }
        return false;
    };
    exo.setPurpose(CanPurpose::Commissioning);
    for (int j = 0; j < kJoints; ++j) {
        exo.configure();
        exo.prepareHoming(j);
        exo.activate();
        if (!cycleUntil(
                [&] { return exo.homing().stage == CanExo::HomingProgress::Stage::Attained; })) {
            return false;
        }
        exo.engageBrake();
        if (!cycleUntil([&] { return r.brake == BrakeState::Engaged; })) return false;
        exo.enterSafeState(FaultCode::None, "homed");
        exo.finishHoming();
    }
    exo.setPurpose(CanPurpose::Session);
    exo.configure();
    return true;
}

// Holds the arm near its power-on posture (a PD on the reading), as a session's hold does.
Vec2 holdTorque(const HardwareReading& r) { return 200.0 * (kPowerOn - r.q) - 5.0 * r.dq; }

// activate(), then the cycle (the arm held) until the brakes are released.
bool enableAndRelease(CanExo& exo, HardwareReading& r) {
    exo.activate();
    for (int k = 0; k < 5000; ++k) {
        if (exo.read(r) == HwStatus::Fault) return false;
        if (r.brake == BrakeState::Released) return true;
        exo.write(holdTorque(r));
    }
    return false;
}

void BM_CanCycleMaster(benchmark::State& state) {
    const DriveConfig config = homedInPlaceConfig();
    // Configure against the emulated drives, then swap in canned answers on a fresh bus:
    // CanExo is configured once and the cycle is what is measured.
    EmulatedDrives drives(PlantParams{}, parseSubject("s2"), 0.001, 1, kPowerOn, config);
    struct Switchable final : CanBus {
        CanBus* target = nullptr;
        CanStatus send(const CanFrame& f) noexcept override { return target->send(f); }
        CanStatus receive(CanFrame& f, double d) noexcept override { return target->receive(f, d); }
        void setFilters(const CanFilter* f, int n) override { target->setFilters(f, n); }
        const CanBusCounters& counters() const noexcept override { return target->counters(); }
        // The emulated drives' clock throughout (the canned answers come at once on it).
        const MonotonicClock& clock() const noexcept override { return *clock_of; }
        const MonotonicClock* clock_of = nullptr;
    } bus;
    bus.clock_of = &drives.masterBus().clock();
    bus.target = &drives.masterBus();
    CanExo exo(bus, config, 0.001);
    HardwareReading reading;
    if (!homeInPlace(exo) || !enableAndRelease(exo, reading)) {
        state.SkipWithError(exo.fault().message.data());
        return;
    }
    std::array<std::int32_t, kJoints> counts{};
    for (int j = 0; j < kJoints; ++j) {
        counts[j] = static_cast<std::int32_t>(std::lround(config.joints[j].countsAt(reading.q[j])));
    }
    VirtualCanNetwork net;
    VirtualCanEndpoint& master = net.addEndpoint();
    CannedDrives canned(net, config, counts);
    bus.target = &master;
    const Vec2 torque(3.0, -2.0);
    for (auto _ : state) {
        benchmark::DoNotOptimize(exo.read(reading));
        benchmark::DoNotOptimize(exo.write(torque));
    }
    if (exo.state() != HardwareState::Active) state.SkipWithError(exo.fault().message.data());
}
BENCHMARK(BM_CanCycleMaster);

void BM_CanCycleEmulated(benchmark::State& state) {
    const DriveConfig config = homedInPlaceConfig();
    auto drives = std::make_unique<EmulatedDrives>(PlantParams{}, parseSubject("s2"), 0.001, 1,
                                                   kPowerOn, config);
    auto exo = std::make_unique<CanExo>(drives->masterBus(), config, 0.001);
    HardwareReading reading;
    if (!homeInPlace(*exo) || !enableAndRelease(*exo, reading)) {
        state.SkipWithError(exo->fault().message.data());
        return;
    }
    for (auto _ : state) {
        benchmark::DoNotOptimize(exo->read(reading));
        benchmark::DoNotOptimize(exo->write(holdTorque(reading)));
    }
    if (exo->state() != HardwareState::Active) state.SkipWithError(exo->fault().message.data());
}
BENCHMARK(BM_CanCycleEmulated);

// As BM_NnItsmStepAdapting in bench_control.cpp: ||s|| above delta, RK4 every step.
void BM_ControllerStep(benchmark::State& state) {
    NnItsmController controller(NnItsmParams{});
    const Exercise exercise = paperProtocol();
    controller.step({0.0, Vec2(0.0, 0.785), Vec2::Zero(), desiredAt(exercise, 0.0)});
    long k = 1;
    for (auto _ : state) {
        const double t = static_cast<double>(k % 1000) * 0.001;
        const Vec2 dq(-0.8 + 0.1 * std::sin(t), 0.6);
        benchmark::DoNotOptimize(
            controller.step({t, Vec2(0.0, 0.785), dq, desiredAt(exercise, t)}));
        if (++k % 1000 == 0) {
            state.PauseTiming();
            controller.clearLearnedState();
            controller.reset();
            controller.step({0.0, Vec2(0.0, 0.785), Vec2::Zero(), desiredAt(exercise, 0.0)});
            state.ResumeTiming();
        }
    }
}
BENCHMARK(BM_ControllerStep);

}  // namespace
}  // namespace exo::hal

BENCHMARK_MAIN();
