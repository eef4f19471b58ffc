#pragma once
// A master made of raw frames for the emulator's own tests (no CanExo: what the drive
// does is tested against its specification, not against our master): SDO by
// canopen::SdoClient, the CiA 301 PDO mapping procedure, SYNC cycles paced on a test
// ManualClock, and every frame a listener endpoint saw, with its arrival time.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hal/canopen/cob_id.h"
#include "hal/canopen/nmt.h"
#include "hal/canopen/sdo_client.h"
#include "hal/cia402/cia402_state.h"
#include "hal/clock/manual_clock.h"
#include "hal/epos2/emulated_drives.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal::test {

inline constexpr double kPeriod = 0.001;

class RawMaster {
  public:
    RawMaster(EmulatedDrives& drives, ManualClock& clock)
        : clock_(clock), bus_(drives.masterBus()), listener_(drives.network().addEndpoint()) {}

    canopen::SdoClient sdo(int node) { return canopen::SdoClient(bus_, node, 0.05); }
    void writeU8(int node, std::uint16_t i, std::uint8_t s, std::uint8_t v) {
        sdo(node).writeU8(i, s, v);
    }
    void writeU16(int node, std::uint16_t i, std::uint8_t s, std::uint16_t v) {
        sdo(node).writeU16(i, s, v);
    }
    void writeU32(int node, std::uint16_t i, std::uint8_t s, std::uint32_t v) {
        sdo(node).writeU32(i, s, v);
    }
    std::uint32_t read(int node, std::uint16_t i, std::uint8_t s, int bytes) {
        return sdo(node).readUnsigned(i, s, bytes);
    }
    std::int32_t position(int node) {
        return static_cast<std::int32_t>(read(node, epos2::kPositionActual, 0, 4));
    }
    std::uint16_t statusword(int node) {
        return static_cast<std::uint16_t>(read(node, epos2::kStatusword, 0, 2));
    }
    std::uint32_t abortOf(int node, std::uint16_t i, std::uint8_t s, std::uint32_t v, int bytes) {
        try {
            if (bytes == 1) writeU8(node, i, s, static_cast<std::uint8_t>(v));
            if (bytes == 2) writeU16(node, i, s, static_cast<std::uint16_t>(v));
            if (bytes == 4) writeU32(node, i, s, v);
        } catch (const canopen::SdoError& e) {
            return e.abortCode();
        }
        return 0;
    }

    // CiA 301's procedure: disable, unmap, map, type, enable.
    void mapPdo(int node, bool receive, int pdo, const canopen::PdoMapping& m, std::uint8_t type,
                std::uint16_t inhibit_100us = 0) {
        const auto comm = static_cast<std::uint16_t>(
            (receive ? epos2::kRpdoCommunication : epos2::kTpdoCommunication) + pdo);
        const auto map =
            static_cast<std::uint16_t>((receive ? epos2::kRpdoMapping : epos2::kTpdoMapping) + pdo);
        const std::uint32_t cob = receive ? canopen::rpdoId(pdo, node) : canopen::tpdoId(pdo, node);
        writeU32(node, comm, 1, cob | epos2::kPdoDisabled);
        writeU8(node, map, 0, 0);
        for (int i = 0; i < m.size(); ++i) {
            writeU32(node, map, static_cast<std::uint8_t>(i + 1), m.entry(i).mappingWord());
        }
        writeU8(node, map, 0, static_cast<std::uint8_t>(m.size()));
        writeU8(node, comm, 2, type);
        if (!receive) writeU16(node, comm, epos2::kPdoInhibitTime, inhibit_100us);
        writeU32(node, comm, 1, cob);
    }
    void nmt(canopen::NmtCommand c, int node) { bus_.send(canopen::makeNmtFrame(c, node)); }

    // Our bench's wiring: output 2 ready/fault, output 1 the brake (general purpose A).
    void wireBrake(int node) {
        writeU16(node, epos2::kDigitalOutputConfiguration, 1,
                 epos2::kOutputFunctionGeneralPurposeA);
        writeU16(node, epos2::kDigitalOutputConfiguration, 2, epos2::kOutputFunctionReadyFault);
    }
    void brake(int node, bool released) {
        writeU16(node, epos2::kDigitalOutputFunctionalities, 1,
                 released ? epos2::kBrakeReleaseBit : 0);
    }
    // Inputs 1 / 2 as the given functionalities, both limit switches in the execution mask.
    void limitSwitches(int node, std::uint16_t input1, std::uint16_t input2) {
        writeU16(node, epos2::kDigitalInputConfiguration, 1, input1);
        writeU16(node, epos2::kDigitalInputConfiguration, 2, input2);
    }
    void enable(int node, std::int8_t mode) {
        sdo(node).writeI8(epos2::kModesOfOperation, 0, mode);
        writeU16(node, epos2::kControlword, 0, cia402::kShutdown);
        writeU16(node, epos2::kControlword, 0, cia402::kEnableOperation);
    }
    // Current mode with the brake released and the motor current set by SDO (at once).
    void currentMode(int node, std::int16_t ma) {
        wireBrake(node);
        enable(node, epos2::kCurrentMode);
        writeU16(node, epos2::kCurrentModeSetpoint, 0, static_cast<std::uint16_t>(ma));
        brake(node, true);
    }

    // One period: SYNC at the period's start (the clock jumps there), `rpdos` at
    // `rpdo_at` after it, frames received until the period's end; then the next period.
    std::vector<CanFrame> cycle(const std::vector<CanFrame>& rpdos = {}, double rpdo_at = 0.0007) {
        if (next_sync_ < clock_.now()) next_sync_ = clock_.now();
        clock_.advanceTo(next_sync_);
        last_sync_ = next_sync_;
        bus_.send(canopen::makeSyncFrame());
        std::vector<CanFrame> got;
        collect(got, last_sync_ + rpdo_at);
        for (const CanFrame& f : rpdos) bus_.send(f);
        collect(got, last_sync_ + 0.999 * kPeriod);
        next_sync_ = last_sync_ + kPeriod;
        return got;
    }
    void cycles(int n) {
        for (int k = 0; k < n; ++k) cycle();
    }
    double lastSync() const { return last_sync_; }
    // What the passive listener saw since the last call, waiting `wait` seconds for the
    // frames still on the wire.
    std::vector<CanFrame> heard(double wait = 0.0) {
        std::vector<CanFrame> all;
        const double until = clock_.now() + wait;
        CanFrame f;
        while (listener_.receive(f, until) == CanStatus::Ok) all.push_back(f);
        return all;
    }
    CanBus& bus() { return bus_; }
    VirtualCanEndpoint& listener() { return listener_; }

  private:
    void collect(std::vector<CanFrame>& got, double until) {
        CanFrame f;
        while (bus_.receive(f, until) == CanStatus::Ok) got.push_back(f);
    }

    ManualClock& clock_;
    CanBus& bus_;
    VirtualCanEndpoint& listener_;
    double next_sync_ = 0.0;
    double last_sync_ = 0.0;
};

inline const CanFrame* find(const std::vector<CanFrame>& frames, std::uint32_t id) {
    for (const CanFrame& f : frames) {
        if (f.id == id) return &f;
    }
    return nullptr;
}

}  // namespace exo::hal::test
