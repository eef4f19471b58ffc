#pragma once
// An emulated EPOS2 drive: a CANopen slave on any CanBus (the virtual bus in tests and
// `can-emulated`, SocketCAN in the VM test) with the object dictionary entries we use,
// NMT, the CiA 402 state machine, an SDO server, heartbeat producer, EMCY and PDOs,
// driving joint `joint` of an EmulatedPlant. The plant and scheduled faults run on the
// SYNC (every SYNC is one control period); the heartbeat producer runs on the bus's
// clock, checked at each SYNC. Real-time safe after construction.
#include <array>
#include <cstdint>

#include "hal/can/can_bus.h"
#include "hal/can/virtual_can_bus.h"
#include "hal/canopen/nmt.h"
#include "hal/canopen/sdo_server.h"
#include "hal/cia402/cia402_device.h"
#include "hal/epos2/emulated_fault.h"
#include "hal/epos2/emulated_plant.h"
#include "hal/epos2/epos2_object_dictionary.h"

namespace exo::hal {

class Epos2Emulator final : public CanResponder {
  public:
    Epos2Emulator(CanBus& bus, int node_id, int joint, EmulatedPlant& plant);

    // Handles one queued frame (the virtual bus pumps this); false when none was queued.
    bool serviceOneFrame() noexcept override;
    // Handles every queued frame (a transport that is not pumped: call it in a loop).
    int serviceAll() noexcept;

    // Takes effect now / at the first SYNC whose time (s, (SYNC count - 1) * dt) >= at.
    // EmulatedFault::BusOff is not a drive fault and is ignored here.
    void inject(EmulatedFault fault) noexcept;
    bool schedule(EmulatedFault fault, double at) noexcept;
    // The drive's own reaction to a bus-off of its CAN controller (EPOS2: error 0x81FD,
    // power stage off): no torque without a master.
    void onBusOff() noexcept { enterFault(0x81FD, false); }

    int nodeId() const noexcept { return node_; }
    cia402::State state() const noexcept { return device_.state(); }
    canopen::NmtState nmtState() const noexcept { return nmt_; }
    double time() const noexcept;
    long syncCount() const noexcept { return syncs_; }

  private:
    void handle(const CanFrame& frame) noexcept;
    void onNmt(const CanFrame& frame) noexcept;
    void onSync() noexcept;
    void onRpdo(const CanFrame& frame) noexcept;
    void applyControlword(std::uint16_t controlword) noexcept;
    void sendTpdos() noexcept;
    void enterFault(std::uint16_t emcy_code, bool send_emcy) noexcept;
    void refreshValues() noexcept;
    void send(const CanFrame& frame) noexcept;

    struct Scheduled {
        EmulatedFault fault = EmulatedFault::BusOff;
        double at = 0.0;
        bool pending = false;
    };

    CanBus& bus_;
    int node_;
    int joint_;
    EmulatedPlant& plant_;
    epos2::Epos2ObjectDictionary od_;
    canopen::SdoServer sdo_;
    cia402::Device device_;
    canopen::NmtState nmt_ = canopen::NmtState::PreOperational;
    long syncs_ = 0;
    double next_heartbeat_ = 0.0;  // s, on bus_.clock()
    bool heartbeat_lost_ = false;
    bool sync_silent_ = false;
    bool corrupt_next_ = false;
    std::int32_t position_offset_ = 0;  // counts, from encoder-jump
    std::array<Scheduled, 8> scheduled_{};
};

}  // namespace exo::hal
