#include "hal/epos2/socket_can_drives.h"

#include <poll.h>

#include <cerrno>

#include "hal/canopen/cob_id.h"
#include "hal/clock/monotonic_clock.h"

namespace exo::hal {

SocketCanDrives::SocketCanDrives(const std::string& interface_name, const PlantParams& plant,
                                 const SubjectSpec& subject, double dt, std::uint64_t seed,
                                 const Vec2& initial_position, const DriveConfig& drives)
    : plant_(plant, subject, dt, seed, initial_position) {
    drives.validate();
    for (int j = 0; j < kJoints; ++j) {
        const int node = drives.joints[j].node_id;
        buses_[j] = std::make_unique<SocketCanBus>(interface_name);
        // The other drive's traffic stays in the kernel.
        const CanFilter mine[] = {{canopen::kNmtId, 0x7FF},
                                  {canopen::kSyncId, 0x7FF},
                                  {static_cast<std::uint32_t>(node), 0x07F},
                                  {canopen::heartbeatId(drives.master_node_id), 0x7FF}};
        buses_[j]->setFilters(mine, 4);
        drives_[j] = std::make_unique<Epos2Emulator>(*buses_[j], node, j, plant_);
    }
}

Vec2 SocketCanDrives::plantTorque() const noexcept {
    Vec2 torque;
    for (int j = 0; j < kJoints; ++j) {
        torque[j] = plant_.appliedCurrent(j) * plant_.params().actuators[j].torquePerAmp();
    }
    return torque;
}

void SocketCanDrives::serve(const std::atomic<bool>& stop, EmulatorLog* log) {
    for (auto& drive : drives_) drive->setObserver(log);
    std::array<pollfd, kJoints> fds{};
    for (int j = 0; j < kJoints; ++j) fds[j] = {buses_[j]->fileDescriptor(), POLLIN, 0};
    const timespec tick{0, 1'000'000};
    while (!stop.load(std::memory_order_relaxed)) {
        // EINTR (the stopping signal) just ends the wait.
        ppoll(fds.data(), fds.size(), &tick, nullptr);
        for (auto& drive : drives_) drive->serviceAll();
        if (log != nullptr) log->noteTorque(plantTorque(), systemMonotonicClock().now());
    }
    for (auto& drive : drives_) drive->setObserver(nullptr);
}

}  // namespace exo::hal
