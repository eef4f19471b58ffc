#pragma once
// The bus budget of our cycle (hal/README.md), from the PDO layout and the bitrate, before the
// bus is opened: every frame at its worst-case length (bit stuffing included), so that what
// the budget admits fits whatever the data.
//   cycle: SYNC, both drives' synchronous TPDOs, both RPDO1 setpoints, and the heartbeats'
//     share of a period (the master's and the drives', every heartbeat period);
//   TPDO arrival: SYNC, the drive's SYNC-to-TPDO time (drives.yaml sync_response_s), then
//     both drives' TPDOs back to back: the latest the master can have them.
// Refused: a cycle over bus_load_limit of the period (no standard sets one; 0.6 leaves 40 %
// of every period for what the cycle does not plan: SDO answers, EMCY bursts, TPDO3 as the
// limit switches change, a retransmitted frame after an error, and the jitter of a PC's
// SYNC), or TPDOs that cannot arrive within tpdo_wait_s.
#include <string>

#include "hal/epos2/drive_config.h"

namespace exo::hal {

struct BusBudget {
    double bitrate = 0.0;         // bit/s
    int tpdo_frames = 0;          // a cycle, both drives
    int cycle_bits = 0;           // worst case, per period
    double cycle_share = 0.0;     // of the period
    double tpdo_arrival_s = 0.0;  // worst case, after the SYNC is sent
    double limit_share = 0.0;     // drives.yaml bus_load_limit
    double tpdo_wait_s = 0.0;     // drives.yaml
    bool fits() const noexcept {
        return cycle_share <= limit_share + 1e-12 && tpdo_arrival_s <= tpdo_wait_s + 1e-12;
    }
};

BusBudget busBudget(const DriveConfig& drives, double period);
// One line a person reads: "compact at 1000 kbit/s: 495 of 1000 bits (49 %, limit 60 %),
// TPDOs by 475 us (wait 500 us)".
std::string describe(const BusBudget& budget, PdoLayout layout);
// Throws std::invalid_argument naming the figures and what to change when it does not fit.
void requireBusBudget(const DriveConfig& drives, double period);

}  // namespace exo::hal
