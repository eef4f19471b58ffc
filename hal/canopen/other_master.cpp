#include "hal/canopen/other_master.h"

#include <stdexcept>

#include <fmt/format.h>

#include "hal/canopen/cob_id.h"

namespace exo::hal::canopen {
namespace {

bool ours(int node, const std::array<int, 2>& drives) noexcept {
    return node == drives[0] || node == drives[1];
}

}  // namespace

OtherMasterSign otherMasterSign(const CanFrame& f, int master_node,
                                const std::array<int, 2>& drives, int& node) noexcept {
    node = 0;
    if (f.error || f.extended || f.rtr) return OtherMasterSign::None;
    if (f.id == kSyncId) return OtherMasterSign::Sync;
    if (f.id == heartbeatId(master_node)) return OtherMasterSign::MasterHeartbeat;
    if (f.id == kNmtId) {
        if (f.dlc != 2 || (f.data[1] != 0 && !ours(f.data[1], drives)))
            return OtherMasterSign::None;
        node = f.data[1];
        return OtherMasterSign::NmtCommand;
    }
    const int to = nodeOf(f.id);
    if (!ours(to, drives)) return OtherMasterSign::None;
    node = to;
    for (int pdo = 0; pdo < 4; ++pdo) {
        if (f.id == rpdoId(pdo, to)) return OtherMasterSign::Rpdo;
    }
    if (f.id == sdoRequestId(to)) return OtherMasterSign::SdoRequest;
    node = 0;
    return OtherMasterSign::None;
}

OtherMasterSeen listenForOtherMaster(CanBus& bus, double window_s, int master_node,
                                     const std::array<int, 2>& drives,
                                     const std::string& bus_name) {
    const double start = bus.clock().now();
    const double deadline = start + window_s;
    for (;;) {
        CanFrame f;
        const CanStatus status = bus.receive(f, deadline);
        if (status == CanStatus::WouldBlock) return {};  // the window is over, all quiet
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
        if (f.timestamp < start) continue;
        OtherMasterSeen seen;
        seen.sign = otherMasterSign(f, master_node, drives, seen.node);
        seen.after = f.timestamp - start;
        if (seen.seen()) return seen;  // refused at once: no need to hear more
    }
}

std::string describeOtherMaster(const OtherMasterSeen& s, int master_node, double window_s,
                                const std::string& bus_name) {
    std::string what;
    switch (s.sign) {
        case OtherMasterSign::Sync:
            what = "SYNC frames";
            break;
        case OtherMasterSign::MasterHeartbeat:
            what = fmt::format("heartbeats of master node {}", master_node);
            break;
        case OtherMasterSign::Rpdo:
            what = fmt::format("RPDOs to our drive node {}", s.node);
            break;
        case OtherMasterSign::SdoRequest:
            what = fmt::format("SDO requests to our drive node {} (a set-up or a tool)", s.node);
            break;
        case OtherMasterSign::NmtCommand:
            what = s.node == 0 ? std::string("NMT commands to all nodes")
                               : fmt::format("NMT commands to our drive node {}", s.node);
            break;
        case OtherMasterSign::None:
            what = "nothing";
            break;
    }
    return fmt::format("{} from another master on {} (heard {:.0f} ms into {:.0f} ms of listening)",
                       what, bus_name, s.after * 1e3, window_s * 1e3);
}

}  // namespace exo::hal::canopen
