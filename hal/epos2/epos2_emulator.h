#pragma once
// An emulated EPOS2 drive: a CANopen slave on any CanBus (the virtual bus in tests and
// `can-emulated`, SocketCAN in the VM test) with the object dictionary entries we use,
// NMT, the CiA 402 state machine, an SDO server, heartbeat producer, EMCY and PDOs,
// driving joint `joint` of an EmulatedPlant. The plant and scheduled faults run on the
// SYNC (every SYNC is one control period); the heartbeat producer runs on the bus's
// clock, checked at each SYNC and at checkTimeouts().
//
// Heartbeat consumer (0x1016 sub 1 = master node << 16 | timeout ms), as on the EPOS2:
// watching starts with the first heartbeat of that node after the entry is written; when
// none comes for the timeout (measured on the bus's clock: frame receive times, and
// checkTimeouts()' now) the drive reacts to the communication error by itself: quick
// stop, then Fault, current off, and EMCY 0x8130 (heartbeat / life guard error). Every
// received frame first checks the timeout at its receive time, so on the virtual bus a
// master back from a stall finds the drive faulted; a transport that is not pumped calls
// serviceAll(), which checks at the clock's now. Real-time safe after construction.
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

// Told of what a bench log wants to see; called on the drive's thread, at the event's
// time on the bus's clock.
class Epos2Observer {
  public:
    virtual ~Epos2Observer() = default;
    virtual void onStateChanged(int node, cia402::State from, cia402::State to,
                                double time) noexcept = 0;
    virtual void onMasterHeartbeat(int node, double time) noexcept = 0;
};

class Epos2Emulator final : public CanResponder {
  public:
    Epos2Emulator(CanBus& bus, int node_id, int joint, EmulatedPlant& plant);

    // Handles one queued frame (the virtual bus pumps this); false when none was queued.
    bool serviceOneFrame() noexcept override;
    // Handles every queued frame, then checks the timeouts (a transport that is not
    // pumped: call it in a loop, at least every millisecond or so).
    int serviceAll() noexcept;
    // The heartbeat consumer's timeout and the producer, at the bus clock's now.
    void checkTimeouts() noexcept;
    void setObserver(Epos2Observer* observer) noexcept { observer_ = observer; }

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
    // The heartbeat consumer: watching (a first heartbeat came), and the last one's time.
    bool watchingMaster() const noexcept { return consumer_armed_; }
    double lastMasterHeartbeat() const noexcept { return master_last_; }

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
    void produceHeartbeat(double now) noexcept;
    void superviseMaster(double now) noexcept;
    void onMasterHeartbeat(double time) noexcept;
    void noteState() noexcept;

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
    double next_heartbeat_ = 0.0;       // s, on bus_.clock()
    double now_ = 0.0;                  // s, bus clock: the event being handled
    std::uint32_t consumer_entry_ = 0;  // 0x1016 sub 1 as last seen
    bool consumer_armed_ = false;
    double master_last_ = 0.0;  // s, bus clock
    cia402::State noted_state_ = cia402::State::NotReadyToSwitchOn;
    Epos2Observer* observer_ = nullptr;
    bool heartbeat_lost_ = false;
    bool sync_silent_ = false;
    bool corrupt_next_ = false;
    std::int32_t position_offset_ = 0;  // counts, from encoder-jump
    std::array<Scheduled, 8> scheduled_{};
};

}  // namespace exo::hal
