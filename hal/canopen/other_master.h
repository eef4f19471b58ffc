#pragma once
// Is another CANopen master driving the bus? Listened for before the set-up sends
// anything: SYNC (0x080), a heartbeat with the master's node id, or an RPDO to one of
// our drives comes only from a master. The drives' own traffic (TPDOs, heartbeats, EMCY,
// SDO answers) is expected. Our own frames are never received by our own endpoint
// (SocketCAN loops them back to the other sockets only; the virtual bus likewise).
// Not real-time.
#include <array>
#include <string>

#include "hal/can/can_bus.h"

namespace exo::hal::canopen {

struct OtherMasterTraffic {
    int syncs = 0;
    int master_heartbeats = 0;
    int rpdos = 0;
    int rpdo_node = 0;  // the drive the first RPDO was for
    bool seen() const noexcept { return syncs + master_heartbeats + rpdos > 0; }
};

// The kind of frame `f` is, counted into `traffic`; drive traffic counts nothing.
void countOtherMasterFrame(const CanFrame& f, int master_node, const std::array<int, 2>& drives,
                           OtherMasterTraffic& traffic) noexcept;

// Receives on `bus` until `window_s` of its clock have passed (no waiting on a bus
// where nothing arrives by waiting: the virtual one) and counts another master's
// frames stamped from the start of the listening on. Throws std::runtime_error when
// the bus is off or failing.
OtherMasterTraffic listenForOtherMaster(CanBus& bus, double window_s, int master_node,
                                        const std::array<int, 2>& drives,
                                        const std::string& bus_name);

// "SYNC frames from another master on can0 (12 in 20 ms)", the kinds seen, joined.
std::string describeOtherMaster(const OtherMasterTraffic& traffic, int master_node, double window_s,
                                const std::string& bus_name);

}  // namespace exo::hal::canopen
