#include "hal/canopen/bus_budget.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "hal/can/can_bit_timing.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal {

BusBudget busBudget(const DriveConfig& d, double period) {
    BusBudget b;
    b.bitrate = d.bitrate;
    b.limit_share = d.bus_load_limit;
    b.tpdo_wait_s = d.tpdo_wait_s;
    const bool compact = d.pdo_layout == PdoLayout::Compact;
    const int tpdo_bits = compact ? worstCaseFrameBits(epos2::kTpdo1CompactMapping.byteLength())
                                  : worstCaseFrameBits(epos2::kTpdo1Mapping.byteLength()) +
                                        worstCaseFrameBits(epos2::kTpdo2Mapping.byteLength());
    b.tpdo_frames = kJoints * (compact ? 1 : 2);
    const int sync_bits = worstCaseFrameBits(0);
    const int setpoint_bits = worstCaseFrameBits(epos2::kRpdo1SetpointMapping.byteLength());
    // The master's heartbeat and each drive's, spread over their periods.
    const double heartbeat_bits =
        worstCaseFrameBits(1) *
        (period * 1e3 / d.master_heartbeat_ms + kJoints * period * 1e3 / d.heartbeat_producer_ms);
    b.cycle_bits = sync_bits + kJoints * (tpdo_bits + setpoint_bits) +
                   static_cast<int>(std::ceil(heartbeat_bits));
    b.cycle_share = b.cycle_bits / (d.bitrate * period);
    b.tpdo_arrival_s =
        (sync_bits + kJoints * tpdo_bits) / static_cast<double>(d.bitrate) + d.sync_response_s;
    return b;
}

std::string describe(const BusBudget& b, PdoLayout layout) {
    return fmt::format(
        "{} mapping at {:.0f} kbit/s: {} of {:.0f} bits a period ({:.0f} %, limit {:.0f} %), the "
        "TPDOs in by {:.0f} us after SYNC (wait {:.0f} us)",
        pdoLayoutName(layout), b.bitrate / 1000.0, b.cycle_bits, b.cycle_bits / b.cycle_share,
        b.cycle_share * 100.0, b.limit_share * 100.0, b.tpdo_arrival_s * 1e6, b.tpdo_wait_s * 1e6);
}

void requireBusBudget(const DriveConfig& drives, double period) {
    const BusBudget b = busBudget(drives, period);
    if (b.fits()) return;
    std::string fix;
    if (drives.pdo_layout == PdoLayout::Classic) {
        fix =
            "use pdo_mapping: compact (statusword, position and current in one 8-byte TPDO per "
            "drive), ";
    }
    throw std::invalid_argument(fmt::format(
        "the drives' cycle does not fit the bus: {}. In drives.yaml {}raise bitrate (up to "
        "1000000), or lengthen the control period",
        describe(b, drives.pdo_layout), fix));
}

}  // namespace exo::hal
