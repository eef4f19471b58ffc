#include "hal/canopen/other_master.h"

#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hal/canopen/cob_id.h"

namespace exo::hal::canopen {

void countOtherMasterFrame(const CanFrame& f, int master_node, const std::array<int, 2>& drives,
                           OtherMasterTraffic& traffic) noexcept {
    if (f.error || f.extended || f.rtr) return;
    if (f.id == kSyncId) {
        ++traffic.syncs;
        return;
    }
    if (f.id == heartbeatId(master_node)) {
        ++traffic.master_heartbeats;
        return;
    }
    for (const int node : drives) {
        for (int pdo = 0; pdo < 4; ++pdo) {
            if (f.id != rpdoId(pdo, node)) continue;
            if (traffic.rpdos++ == 0) traffic.rpdo_node = node;
            return;
        }
    }
}

OtherMasterTraffic listenForOtherMaster(CanBus& bus, double window_s, int master_node,
                                        const std::array<int, 2>& drives,
                                        const std::string& bus_name) {
    OtherMasterTraffic traffic;
    const double start = bus.clock().now();
    const double deadline = start + window_s;
    for (;;) {
        CanFrame f;
        const CanStatus status = bus.receive(f, deadline);
        if (status == CanStatus::WouldBlock) return traffic;  // the window is over
        if (status == CanStatus::BusOff) {
            throw std::runtime_error(fmt::format(
                "{} is bus-off (or down) while listening for another master before the set-up; "
                "check the wiring, termination and bitrate, then bring the interface up",
                bus_name));
        }
        if (status != CanStatus::Ok) {
            throw std::runtime_error(fmt::format(
                "{}: CAN transport error while listening for another master before the set-up",
                bus_name));
        }
        // Queued before we listened: a master that has stopped since is no master now.
        if (f.timestamp >= start) countOtherMasterFrame(f, master_node, drives, traffic);
    }
}

std::string describeOtherMaster(const OtherMasterTraffic& t, int master_node, double window_s,
                                const std::string& bus_name) {
    std::vector<std::string> kinds;
    if (t.syncs > 0) kinds.push_back(fmt::format("{} SYNC frames", t.syncs));
    if (t.master_heartbeats > 0) {
        kinds.push_back(
            fmt::format("{} heartbeats of master node {}", t.master_heartbeats, master_node));
    }
    if (t.rpdos > 0) {
        kinds.push_back(
            fmt::format("{} RPDOs to our drives (the first to node {})", t.rpdos, t.rpdo_node));
    }
    return fmt::format("{} from another master on {} in {:.0f} ms", fmt::join(kinds, ", "),
                       bus_name, window_s * 1e3);
}

}  // namespace exo::hal::canopen
