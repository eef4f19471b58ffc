// The cycle's timing on the emulated bus (can-emulated: EmulatedDrives on its own clock,
// frames taking their bit time): when the last TPDO arrives after the master's SYNC and
// how much of the period the cycle's frames (SYNC, TPDOs, RPDO1 2-byte setpoint to each
// drive) occupy, for the classic and compact mappings at 1 Mbit/s and 500 kbit/s.
// Deterministic (simulated time): the figures are printed, and checked against the bits
// of the frames themselves.
#include <gtest/gtest.h>

#include <cstdio>

#include "hal/can/can_bit_timing.h"
#include "hal/canopen/cob_id.h"
#include "hal/canopen/nmt.h"
#include "hal/canopen/sdo_client.h"
#include "hal/epos2/emulated_drives.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal {
namespace {

constexpr double kDt = 0.001;

struct CycleFigures {
    double last_tpdo_s = 0.0;  // after the SYNC was sent
    double load = 0.0;         // of the period
    int tpdos = 0;
};

void mapPdo(canopen::SdoClient& sdo, std::uint16_t comm, std::uint16_t map, std::uint32_t cob,
            const canopen::PdoMapping& m) {
    sdo.writeU32(comm, 1, cob | epos2::kPdoDisabled);
    sdo.writeU8(map, 0, 0);
    for (int i = 0; i < m.size(); ++i) {
        sdo.writeU32(map, static_cast<std::uint8_t>(i + 1), m.entry(i).mappingWord());
    }
    sdo.writeU8(map, 0, static_cast<std::uint8_t>(m.size()));
    sdo.writeU8(comm, 2, epos2::kTransmissionOnSync);
    sdo.writeU32(comm, 1, cob);
}

CycleFigures measure(bool compact, double bitrate) {
    EmulatedDevice device;
    device.bitrate = bitrate;
    EmulatedDrives drives(PlantParams{}, parseSubject("exo"), kDt, 1, device,
                          driveConfigFor(PlantParams{}));
    CanBus& bus = drives.masterBus();
    for (int node = 1; node <= 2; ++node) {
        canopen::SdoClient sdo(bus, node);
        mapPdo(sdo, epos2::kRpdoCommunication, epos2::kRpdoMapping, canopen::rpdoId(0, node),
               epos2::kRpdo1SetpointMapping);
        mapPdo(sdo, epos2::kTpdoCommunication, epos2::kTpdoMapping, canopen::tpdoId(0, node),
               compact ? epos2::kTpdo1CompactMapping : epos2::kTpdo1Mapping);
        if (!compact) {
            mapPdo(sdo, epos2::kTpdoCommunication + 1, epos2::kTpdoMapping + 1,
                   canopen::tpdoId(1, node), epos2::kTpdo2Mapping);
        }
        bus.send(canopen::makeNmtFrame(canopen::NmtCommand::Start, node));
    }
    const int expected = compact ? 2 : 4;
    CycleFigures f;
    for (int k = 0; k < 5; ++k) {
        bus.send(canopen::makeSyncFrame());
        const double sync_at = drives.clock().now();  // the SYNC's send time (paced)
        const std::uint64_t bits_before = drives.network().wireBits();
        int tpdos = 0;
        double last = 0.0;
        CanFrame got;
        while (tpdos < expected && bus.receive(got, sync_at + 3 * kDt) == CanStatus::Ok) {
            if (canopen::functionOf(got.id) == 0x180 || canopen::functionOf(got.id) == 0x280) {
                ++tpdos;
                last = got.timestamp;
            }
        }
        for (int node = 1; node <= 2; ++node) {
            const std::uint32_t v[] = {canopen::asRaw(-250, 16)};
            bus.send(epos2::kRpdo1SetpointMapping.encode(canopen::rpdoId(0, node), v));
        }
        while (bus.receive(got, drives.clock().now() + 0.5 * kDt) == CanStatus::Ok) {
        }
        f.tpdos = tpdos;
        f.last_tpdo_s = last - sync_at;
        f.load = static_cast<double>(drives.network().wireBits() - bits_before) / bitrate / kDt;
    }
    return f;
}

TEST(CanCycleTiming, TheLastTpdoAndTheBusLoadPerMappingAndBitrate) {
    std::printf(
        "mapping  bitrate     last TPDO after SYNC  cycle bus load (SYNC + TPDOs + 2 RPDO1)\n");
    for (const bool compact : {false, true}) {
        for (const double bitrate : {1'000'000.0, 500'000.0}) {
            const CycleFigures f = measure(compact, bitrate);
            ASSERT_EQ(f.tpdos, compact ? 2 : 4);
            std::printf("%-8s %4.0f kbit/s  %6.1f us             %5.1f %%\n",
                        compact ? "compact" : "classic", bitrate / 1000.0, f.last_tpdo_s * 1e6,
                        f.load * 100.0);
            // SYNC's bits, the processing time, the TPDOs' bits back to back.
            const double sync = frameBits(canopen::makeSyncFrame()) / bitrate;
            const double tpdo_min = (compact ? 2 * (47 + 64) : 4 * (47 + 48)) / bitrate;
            EXPECT_GE(f.last_tpdo_s, sync + 150e-6 + tpdo_min);
            EXPECT_LE(
                f.last_tpdo_s,
                sync + 150e-6 +
                    (compact ? 2 * worstCaseFrameBits(8) : 4 * worstCaseFrameBits(6)) / bitrate);
        }
    }
}

// can-emulated's own clock: the master's SYNC goes out no sooner than a period after the
// last one (a paced loop's sleep), and the frames within the period take their wire time.
TEST(CanCycleTiming, TheEmulatedClockPacesTheSyncs) {
    EmulatedDrives drives(PlantParams{}, parseSubject("exo"), kDt, 1, EmulatedDevice{},
                          driveConfigFor(PlantParams{}));
    CanBus& bus = drives.masterBus();
    bus.send(canopen::makeSyncFrame());
    const double first = drives.clock().now();
    CanFrame got;
    EXPECT_EQ(bus.receive(got, first + 0.0002), CanStatus::WouldBlock);
    EXPECT_NEAR(drives.clock().now(), first + 0.0002, 1e-12) << "the wait took its time";
    bus.send(canopen::makeSyncFrame());
    EXPECT_NEAR(drives.clock().now(), first + kDt, 1e-12) << "slept to the next period";
    EXPECT_EQ(bus.receive(got, drives.clock().now() + 0.003), CanStatus::WouldBlock);
    bus.send(canopen::makeSyncFrame());  // late: at once
    EXPECT_NEAR(drives.clock().now(), first + kDt + 0.003, 1e-12);
    EXPECT_EQ(drives.drive(0).syncCount(), 2) << "the third is still on the wire";
}

}  // namespace
}  // namespace exo::hal
