#include "hal/epos2/socket_can_drives.h"

#include <poll.h>

#include <algorithm>
#include <cerrno>

#include "hal/canopen/cob_id.h"
#include "hal/clock/monotonic_clock.h"

namespace exo::hal {

SocketCanDrives::SocketCanDrives(const std::string& interface_name, const PlantParams& plant,
                                 const SubjectSpec& subject, double dt, std::uint64_t seed,
                                 const EmulatedDevice& device, const DriveConfig& drives)
    : plant_(plant, subject, dt, seed, device) {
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
    for (int j = 0; j < kJoints; ++j) torque[j] = plant_.jointTorque(j);
    return torque;
}

void SocketCanDrives::serve(const std::atomic<bool>& stop, EmulatorLog* log) {
    for (auto& drive : drives_) drive->setObserver(log);
    std::array<pollfd, kJoints> fds{};
    for (int j = 0; j < kJoints; ++j) fds[j] = {buses_[j]->fileDescriptor(), POLLIN, 0};
    const MonotonicClock& clock = systemMonotonicClock();
    while (!stop.load(std::memory_order_relaxed)) {
        // Until a frame, the next timer or a millisecond; EINTR (the stopping signal)
        // just ends the wait.
        double wait = 1e-3;
        for (const auto& drive : drives_)
            wait = std::min(wait, drive->nextTimerTime() - clock.now());
        const long ns = wait <= 0.0 ? 0 : static_cast<long>(wait * 1e9);
        const timespec tick{0, ns};
        ppoll(fds.data(), fds.size(), &tick, nullptr);
        for (auto& drive : drives_) drive->serviceAll();
        if (log != nullptr) log->noteTorque(plantTorque(), systemMonotonicClock().now());
    }
    for (auto& drive : drives_) drive->setObserver(nullptr);
}

}  // namespace exo::hal
