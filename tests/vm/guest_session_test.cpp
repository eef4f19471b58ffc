// Runs inside the VM on vcan0: the CanExo master over one SocketCanBus, the two emulated
// EPOS2 drives over their own SocketCanBus sockets (served by a second thread), the
// seed-000 protocol (subject s2) through the session loop: SDO configuration, the 402
// enable sequence, SYNC + PDOs every cycle. Then faults: heartbeat loss, and bus-level
// error frames from another socket, each ending in the safe state. The same session
// through the in-process virtual bus (can-emulated) must track within 10 %.
#include <gtest/gtest.h>
#include <poll.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/control/nn_itsm_controller.h"
#include "core/exercise/exercise.h"
#include "core/exercise/trajectory.h"
#include "core/metrics/tracking_metrics.h"
#include "core/model/plant_choice.h"
#include "hal/can/socket_can_bus.h"
#include "hal/can_exo.h"
#include "hal/canopen/cob_id.h"
#include "hal/epos2/emulated_plant.h"
#include "hal/epos2/epos2_emulator.h"
#include "hal/hardware_backend.h"
#include "supervised_run.h"

namespace exo::hal {
namespace {

const std::string kInterface = "vcan0";
constexpr std::uint64_t kSeed = 1;
constexpr double kTrackingSeconds = 3.0;
// The master waits for the TPDOs after each SYNC. Under software emulation a thread wakes
// in tens to hundreds of microseconds, not the 0.5 ms default budget's few: allow 20 ms.
// The loop runs as fast as the drives answer, so this only bounds a late answer.
constexpr double kVmTpdoWait = 0.02;

double monotonicNow() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

PlantChoice protocolPlant() {
    PlantChoice plant;
    plant.kind = PlantKind::Exo;
    plant.subject = parseSubject("s2");
    return plant;
}

// Serves both emulated drives from their sockets until stopped: one thread, as the
// drives share the plant.
class DriveThread {
  public:
    DriveThread(std::array<Epos2Emulator*, kJoints> drives,
                std::array<SocketCanBus*, kJoints> buses)
        : drives_(drives), buses_(buses), thread_([this] { run(); }) {}
    ~DriveThread() { stop(); }
    void stop() {
        stop_ = true;
        if (thread_.joinable()) thread_.join();
    }

  private:
    void run() {
        std::array<pollfd, kJoints> fds{};
        for (int j = 0; j < kJoints; ++j) fds[j] = {buses_[j]->fileDescriptor(), POLLIN, 0};
        const timespec timeout{0, 5'000'000};
        while (!stop_) {
            ppoll(fds.data(), fds.size(), &timeout, nullptr);
            for (Epos2Emulator* drive : drives_) drive->serviceAll();
        }
    }

    std::array<Epos2Emulator*, kJoints> drives_;
    std::array<SocketCanBus*, kJoints> buses_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

// Puts error frames on the bus from a socket of its own at given steps: first an
// error-passive report (counted, not a reason to stop), then bus-off.
class ErrorFrameInjector final : public StepObserver {
  public:
    ErrorFrameInjector(long passive_step, long bus_off_step)
        : bus_(kInterface), passive_step_(passive_step), bus_off_step_(bus_off_step) {}
    void onStep(const StepRecord& r) override {
        if (r.index == passive_step_) send(0x004 /*CAN_ERR_CRTL*/, 0x20 /*TX passive*/);
        if (r.index == bus_off_step_) {
            send(0x040 /*CAN_ERR_BUSOFF*/, 0);
            bus_off_sent_at = monotonicNow();
        }
    }
    double bus_off_sent_at = 0.0;

  private:
    void send(std::uint32_t error_class, std::uint8_t controller) {
        CanFrame f;
        f.error = true;
        f.id = error_class;
        f.dlc = 8;
        f.data[1] = controller;
        EXPECT_EQ(bus_.send(f), CanStatus::Ok);
    }
    SocketCanBus bus_;
    long passive_step_;
    long bus_off_step_;
};

// Notes the monotonic time right after a given step (the step a drive fault is due).
class StepClock final : public StepObserver {
  public:
    explicit StepClock(long step) : step_(step) {}
    void onStep(const StepRecord& r) override {
        if (r.index == step_) at = monotonicNow();
    }
    double at = -1.0;

  private:
    long step_;
};

struct SocketSession {
    SupervisedRun loop;
    TrackingSummary summary;
    CanBusCounters master;
    CanBusCounters drives;  // both drive sockets together
    CanCounters exo;
    SocketCanErrorCounters master_errors;
    bool master_still_bus_off = false;
    std::array<cia402::State, kJoints> drive_state{};
    long syncs = 0;
    double wall_s = 0.0;
    double bus_off_wall_reaction_s = -1.0;
    double drive_fault_due_mono = -1.0;  // CLOCK_MONOTONIC after the step the fault was due
    double fault_mono = -1.0;            // CLOCK_MONOTONIC of the master's detection
};

struct Faults {
    std::optional<EmulatedFault> drive_fault;  // on joint 0
    double drive_fault_at = 0.0;
    long error_frames_step = -1;  // error-passive here, bus-off 100 steps later
};

SocketSession runOverSocketCan(double duration, const Faults& faults = {}) {
    const NnItsmParams params;
    const double dt = params.dt;
    const PlantChoice plant = protocolPlant();
    const Exercise exercise = paperProtocol();
    DriveConfig drives = driveConfigFor(plant.params);
    drives.tpdo_wait_s = kVmTpdoWait;

    EmulatedPlant emulated(plant.params, plant.subject, dt, kSeed, startPosition(exercise));
    std::array<std::unique_ptr<SocketCanBus>, kJoints> drive_buses;
    std::array<std::unique_ptr<Epos2Emulator>, kJoints> drive;
    for (int j = 0; j < kJoints; ++j) {
        const auto node = static_cast<std::uint32_t>(drives.joints[j].node_id);
        drive_buses[j] = std::make_unique<SocketCanBus>(kInterface);
        // The kernel keeps the other drive's traffic away: NMT, SYNC and this node's COB-IDs.
        const CanFilter mine[] = {
            {canopen::kNmtId, 0x7FF}, {canopen::kSyncId, 0x7FF}, {node, 0x07F}};
        drive_buses[j]->setFilters(mine, 3);
        drive[j] =
            std::make_unique<Epos2Emulator>(*drive_buses[j], static_cast<int>(node), j, emulated);
    }
    if (faults.drive_fault) drive[0]->schedule(*faults.drive_fault, faults.drive_fault_at);
    SocketCanBus master_bus(kInterface);
    CanExo exo(master_bus, drives, dt);

    SocketSession out;
    {
        DriveThread thread({drive[0].get(), drive[1].get()},
                           {drive_buses[0].get(), drive_buses[1].get()});
        NnItsmController controller(params);
        TrackingMetrics metrics(dt, params.delta, exo.torqueLimits());
        std::optional<ErrorFrameInjector> injector;
        StepClock due(std::lround(faults.drive_fault_at / dt));
        std::vector<StepObserver*> observers{&metrics, &due};
        if (faults.error_frames_step >= 0) {
            injector.emplace(faults.error_frames_step, faults.error_frames_step + 100);
            observers.push_back(&*injector);
        }
        const double start = monotonicNow();
        out.loop = runSupervised(exo, controller, exercise, duration, dt, observers);
        const double end = monotonicNow();
        out.wall_s = end - start;
        if (injector && injector->bus_off_sent_at > 0.0)
            out.bus_off_wall_reaction_s = end - injector->bus_off_sent_at;
        out.summary = metrics.summary();
        if (faults.drive_fault) out.drive_fault_due_mono = due.at;
        thread.stop();
    }
    out.master = master_bus.counters();
    out.master_errors = master_bus.errorCounters();
    for (int j = 0; j < kJoints; ++j) {
        out.drives.sent += drive_buses[j]->counters().sent;
        out.drives.received += drive_buses[j]->counters().received;
        out.drive_state[j] = drive[j]->state();
    }
    out.exo = exo.counters();
    if (out.loop.faulted) out.fault_mono = exo.clockEpoch() + out.loop.fault.time;
    out.master_still_bus_off = master_bus.busOff();
    out.syncs = drive[0]->syncCount();
    return out;
}

TrackingSummary runOverVirtualBus(double duration) {
    const NnItsmParams params;
    const PlantChoice plant = protocolPlant();
    const Exercise exercise = paperProtocol();
    HardwareBackendOptions options;
    options.name = "can-emulated";
    options.drives = driveConfigFor(plant.params);
    HardwareBackend backend =
        makeHardwareBackend(options, plant, params.dt, kSeed, startPosition(exercise));
    NnItsmController controller(params);
    TrackingMetrics metrics(params.dt, params.delta, backend.hardware->torqueLimits());
    StepObserver* observers[] = {&metrics};
    const SupervisedRun loop =
        runSupervised(*backend.hardware, controller, exercise, duration, params.dt, observers);
    EXPECT_FALSE(loop.faulted) << loop.fault.message.data();
    return metrics.summary();
}

void printSession(const char* name, const SocketSession& s) {
    std::printf(
        "[session] %s: %ld cycles in %.2f s wall (%.0f us/cycle), %ld SYNCs seen by the "
        "drives; master sent %llu / received %llu frames, drives sent %llu / received "
        "%llu; missed feedback %llu, error frames %llu, unknown COB-IDs %llu\n",
        name, s.loop.steps, s.wall_s,
        1e6 * s.wall_s / static_cast<double>(std::max(1L, s.loop.steps)), s.syncs,
        static_cast<unsigned long long>(s.master.sent),
        static_cast<unsigned long long>(s.master.received),
        static_cast<unsigned long long>(s.drives.sent),
        static_cast<unsigned long long>(s.drives.received),
        static_cast<unsigned long long>(s.exo.missed_feedback),
        static_cast<unsigned long long>(s.exo.error_frames),
        static_cast<unsigned long long>(s.exo.unknown_frames));
}

bool inSafeState(cia402::State s) {
    return s != cia402::State::OperationEnabled;  // amplifiers off: brakes hold the joints
}

TEST(GuestSession, SeedZeroProtocolOverSocketCanTracksAsTheVirtualBus) {
    const SocketSession s = runOverSocketCan(kTrackingSeconds);
    printSession("tracking", s);
    ASSERT_FALSE(s.loop.faulted) << s.loop.fault.message.data();
    const long cycles = std::lround(kTrackingSeconds / NnItsmParams{}.dt);
    EXPECT_EQ(s.loop.steps, cycles);
    EXPECT_GE(s.syncs, cycles);                                             // one SYNC per cycle
    EXPECT_GE(s.master.received, 4u * static_cast<std::uint64_t>(cycles));  // 2 TPDOs per drive
    EXPECT_GE(s.master.sent, 3u * static_cast<std::uint64_t>(cycles));      // SYNC + 2 RPDOs
    // A cycle whose TPDOs came after the wait is counted; the session must not depend on it.
    EXPECT_LE(s.exo.missed_feedback, static_cast<std::uint64_t>(cycles / 100));

    const TrackingSummary virtual_bus = runOverVirtualBus(kTrackingSeconds);
    for (int j = 0; j < kJoints; ++j) {
        const double vm = s.summary.rms_error[j];
        const double in_process = virtual_bus.rms_error[j];
        std::printf(
            "[session] joint %d tracking RMS over %.0f s: SocketCAN (VM) %.6f rad, "
            "can-emulated %.6f rad, difference %.2f %%\n",
            j + 1, kTrackingSeconds, vm, in_process,
            100.0 * std::abs(vm - in_process) / in_process);
        EXPECT_NEAR(vm, in_process, 0.10 * in_process) << "joint " << j + 1;
    }
}

// verifies: RC-17
TEST(GuestSession, HeartbeatLossEndsInTheSafeStateWithinTheConsumerTimeout) {
    constexpr double kAt = 1.0;
    Faults faults;
    faults.drive_fault = EmulatedFault::HeartbeatLoss;
    faults.drive_fault_at = kAt;
    const SocketSession s = runOverSocketCan(2.0, faults);
    printSession("heartbeat-loss", s);
    ASSERT_TRUE(s.loop.faulted);
    EXPECT_EQ(s.loop.fault.code, FaultCode::HeartbeatLost) << s.loop.fault.message.data();
    // The consumer runs on CLOCK_MONOTONIC (the loop here is not paced): the reaction is
    // measured there, from the step the drive fell silent to the master's detection.
    ASSERT_GT(s.drive_fault_due_mono, 0.0);
    const double reaction = s.fault_mono - s.drive_fault_due_mono;
    const DriveConfig d = driveConfigFor(protocolPlant().params);
    EXPECT_GT(reaction, 0.0);
    // The last heartbeat came at most one producer period before; one cycle to see it.
    const double cycle_allowance = 2.0 * kVmTpdoWait;
    EXPECT_LE(reaction,
              (d.heartbeat_consumer_timeout_ms + d.heartbeat_producer_ms) * 1e-3 + cycle_allowance);
    for (int j = 0; j < kJoints; ++j)
        EXPECT_TRUE(inSafeState(s.drive_state[j])) << "joint " << j + 1;
    std::printf(
        "[fault] heartbeat-loss at %.3f s: %s at %.3f s, reaction %.1f ms (CLOCK_MONOTONIC) "
        "(consumer timeout %d ms, heartbeat %d ms); drives left in '%s' / '%s'\n",
        kAt, s.loop.fault.message.data(), s.loop.fault.time, reaction * 1e3,
        d.heartbeat_consumer_timeout_ms, d.heartbeat_producer_ms,
        cia402::stateName(s.drive_state[0]), cia402::stateName(s.drive_state[1]));
}

// verifies: RC-19
TEST(GuestSession, BusOffErrorFrameEndsInTheSafeStateWithinThreeCycles) {
    Faults faults;
    faults.error_frames_step = 900;  // error-passive at step 900, bus-off at step 1000
    const SocketSession s = runOverSocketCan(2.0, faults);
    printSession("error-frames", s);
    ASSERT_TRUE(s.loop.faulted);
    EXPECT_EQ(s.loop.fault.code, FaultCode::BusOff) << s.loop.fault.message.data();
    // The socket decoded both; CanExo counted the error-passive one and stopped on the
    // bus-off status the socket returned for the second.
    EXPECT_EQ(s.master.error_frames, 2u);
    EXPECT_EQ(s.master_errors.error_passive, 1u);
    EXPECT_EQ(s.master_errors.bus_off, 1u);
    EXPECT_EQ(s.exo.error_frames, 1u);
    // The master stopped in the safe state (the loop saw the fault); its socket still
    // refuses to transmit, as a bus-off controller does, so the drives are not told:
    // they keep their state until their own supervision acts.
    EXPECT_TRUE(s.master_still_bus_off);
    const double dt = NnItsmParams{}.dt;
    // The bus-off frame went out after step 1000; the read that saw it is cycle
    // steps + 1 (the loop counts completed steps), so the reaction is steps - 1000 cycles.
    const long cycles = s.loop.steps - 1000;
    const double reaction = static_cast<double>(cycles) * dt;
    EXPECT_GE(cycles, 1);
    EXPECT_LE(cycles, 3);
    std::printf(
        "[fault] error frames: error-passive at step 900 counted, bus-off after step 1000: "
        "%s at %.3f s, reaction %.0f cycle(s) (%.1f ms session, %.1f ms wall until the "
        "loop stopped); drives (not told: the master is bus-off) left in "
        "'%s' / '%s'\n",
        s.loop.fault.message.data(), s.loop.fault.time, reaction / dt, reaction * 1e3,
        s.bus_off_wall_reaction_s * 1e3, cia402::stateName(s.drive_state[0]),
        cia402::stateName(s.drive_state[1]));
}

}  // namespace
}  // namespace exo::hal
