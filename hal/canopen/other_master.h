#pragma once
// Is another CANopen master driving the bus? Listened for before the set-up sends
// anything. Only a master sends SYNC (0x080), a heartbeat with the master's node id,
// RPDOs to our drives, SDO requests to them or NMT commands for them (its own set-up:
// between its set-up and its first SYNC it is otherwise silent). The drives' own traffic
// (TPDOs, heartbeats, EMCY, SDO answers) is expected. Our own frames never come back to
// our own endpoint (SocketCAN loops them back to the other sockets only; the virtual bus
// likewise). Not real-time.
#include <array>
#include <string>

#include "hal/can/can_bus.h"

namespace exo::hal::canopen {

enum class OtherMasterSign { None, Sync, MasterHeartbeat, Rpdo, SdoRequest, NmtCommand };

struct OtherMasterSeen {
    OtherMasterSign sign = OtherMasterSign::None;
    int node = 0;        // Rpdo, SdoRequest, NmtCommand: our drive it was for (0: all)
    double after = 0.0;  // s into the listening
    bool seen() const noexcept { return sign != OtherMasterSign::None; }
};

// What `f` says about another master; `node` as above.
OtherMasterSign otherMasterSign(const CanFrame& f, int master_node,
                                const std::array<int, 2>& drives, int& node) noexcept;

// Receives on `bus` until `window_s` of its clock have passed (no waiting on a bus
// where nothing arrives by waiting: the virtual one) or another master's first frame,
// stamped from the start of the listening on. Throws std::runtime_error when the bus is
// off or failing.
OtherMasterSeen listenForOtherMaster(CanBus& bus, double window_s, int master_node,
                                     const std::array<int, 2>& drives, const std::string& bus_name);

// For the refusal: "SYNC frames from another master on can0 (heard 3 ms into 20 ms of
// listening)". `seen` must have seen something.
std::string describeOtherMaster(const OtherMasterSeen& seen, int master_node, double window_s,
                                const std::string& bus_name);

}  // namespace exo::hal::canopen
