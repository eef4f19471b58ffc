#pragma once
// An emulated EPOS2 drive: a CANopen slave on any CanBus (the virtual bus in tests and
// `can-emulated`, SocketCAN in the VM test and `drive-emulator`) with the object
// dictionary entries we use, NMT, the CiA 402 state machine, an SDO server, heartbeat
// producer and consumer, EMCY and PDOs, driving joint `joint` of an EmulatedPlant in
// motor coordinates (the plant's EmulatedDevice: polarity, index, switches, brake).
// Modelled from the drive's specification, not from what our master does:
//  - Encoder: 0x6064 counts the motor from 0 at power-on (EmulatedEncoder); 0x606C and
//    0x6078 are the motor's; 0x2030 is a motor current.
//  - SYNC: the drive samples (TPDO values, inputs), then applies the synchronous RPDOs
//    (types 0..240) received since the previous SYNC; asynchronous RPDOs (254/255) and
//    SDO writes act on arrival. Synchronous TPDOs (type n: every n-th SYNC; 0: on change)
//    go out `processing time` after the SYNC's reception; asynchronous TPDOs (254/255)
//    when their values change, no sooner than their inhibit time after the last one,
//    and at least every event timer.
//  - Digital inputs (0x2070/0x2071): input 1 is the switch at the joint's low end,
//    input 2 at its high end; a limit switch functionality in the execution mask faults
//    a powered drive (EMCY 0xFF06 / 0xFF07) outside homing mode. Software position
//    limits (0x607D) fault it (EMCY 0xFF09) once it is referenced, when min < max.
//  - Digital outputs (0x2078/0x2079): the brake's coil is energised only while output 1
//    and output 2 are both on (output 1 general purpose A in our wiring, output 2
//    ready/fault: off in Fault) and the drive has its supply.
//  - Homing mode (Epos2Homing), statusword bits 10/12/13 there, bit 15 once referenced.
//  - A power cycle (EmulatedFault::PowerCycle, NMT reset node): everything off, the
//    dictionary at power-on, boot-up message, pre-operational, position from 0, home lost.
// Time: the plant, the homing loop and scheduled faults run on the SYNC (every SYNC is
// one control period); the drive's own timers (TPDOs after the processing time, the
// heartbeat producer, the consumer's timeout, inhibited TPDOs) run on the bus's clock:
// a timed virtual bus calls onTimer() at their times, other transports at every frame
// and at checkTimeouts().
//
// Heartbeat consumer (0x1016 sub 1 = master node << 16 | timeout ms), as on the EPOS2:
// watching starts with the first heartbeat of that node after the entry is written; when
// none comes for the timeout the drive reacts to the communication error by itself:
// quick stop, then Fault, current off, and EMCY 0x8130. Real-time safe after construction.
#include <array>
#include <cstdint>

#include "hal/can/can_bus.h"
#include "hal/can/virtual_can_bus.h"
#include "hal/canopen/nmt.h"
#include "hal/canopen/sdo_server.h"
#include "hal/cia402/cia402_device.h"
#include "hal/epos2/emulated_encoder.h"
#include "hal/epos2/emulated_fault.h"
#include "hal/epos2/emulated_plant.h"
#include "hal/epos2/epos2_homing.h"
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
    static constexpr int kTransmitSlots = 16;

    // The device is the plant's; the processing time its, unless set.
    Epos2Emulator(CanBus& bus, int node_id, int joint, EmulatedPlant& plant);

    // Handles one queued frame (the virtual bus pumps this); false when none was queued.
    bool serviceOneFrame() noexcept override;
    // The drive's own timers (a timed virtual bus runs them).
    double nextTimerTime() const noexcept override;
    void onTimer(double time) noexcept override;
    // Handles every queued frame, then runs the timers due at the clock's now (a
    // transport that is not pumped: call it in a loop, at least every millisecond).
    int serviceAll() noexcept;
    void checkTimeouts() noexcept;
    void setObserver(Epos2Observer* observer) noexcept { observer_ = observer; }
    // SYNC to TPDO (s); 0 sends them while handling the SYNC (an untimed bus).
    void setProcessingTime(double seconds) noexcept { processing_time_ = seconds; }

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
    // What the drive holds (tests and logs; the master reads it over the bus).
    const epos2::Epos2ObjectDictionary& objects() const noexcept { return od_; }
    bool referenced() const noexcept { return referenced_; }
    const Epos2Homing& homing() const noexcept { return homing_; }

  private:
    struct Timed {
        CanFrame frame;
        double due = 0.0;
        bool used = false;
    };
    struct Latched {
        std::array<std::uint32_t, canopen::PdoMapping::kMaxEntries> values{};
        bool pending = false;
    };
    struct TpdoState {
        int syncs = 0;  // since the last synchronous transmission
        bool sent = false;
        CanFrame last;
        double last_time = 0.0;
        bool pending = false;  // changed, held back by the inhibit time
    };
    struct Scheduled {
        EmulatedFault fault = EmulatedFault::BusOff;
        double at = 0.0;
        bool pending = false;
    };

    // epos2_emulator.cpp: frames, NMT, SYNC, faults, timers, power.
    void handle(const CanFrame& frame) noexcept;
    void onNmt(const CanFrame& frame) noexcept;
    void onSync() noexcept;
    void applyControlword(std::uint16_t controlword) noexcept;
    void afterWrite() noexcept;
    void enterFault(std::uint16_t emcy_code, bool send_emcy) noexcept;
    void send(const CanFrame& frame) noexcept;
    void runTimers(double now) noexcept;
    void produceHeartbeat(double now) noexcept;
    void superviseMaster(double now) noexcept;
    void onMasterHeartbeat(double time) noexcept;
    void noteState() noexcept;
    void resetApplication() noexcept;
    void resetCommunication() noexcept;
    // epos2_emulator_pdo.cpp
    void onRpdo(const CanFrame& frame) noexcept;
    void applyRpdo(int n, const std::uint32_t* values) noexcept;
    void applyLatchedRpdos() noexcept;
    CanFrame encodeTpdo(int n) noexcept;
    void sendSyncTpdos() noexcept;
    void checkAsyncTpdos() noexcept;
    void sendAt(const CanFrame& frame, double due) noexcept;
    void flushDue(double now) noexcept;
    double nextPdoTimer() const noexcept;
    // epos2_emulator_drive.cpp: the drive's functions on the plant.
    void refreshValues() noexcept;
    std::uint16_t statusword() const noexcept;
    std::uint16_t inputFunctionalities() const noexcept;  // before the mask
    void superviseInputs() noexcept;
    void updateOutputs() noexcept;
    void driveMotor() noexcept;
    void stepHoming() noexcept;
    bool powered() const noexcept;
    double currentLimit() const noexcept;

    CanBus& bus_;
    int node_;
    int joint_;
    EmulatedPlant& plant_;
    epos2::Epos2ObjectDictionary od_;
    canopen::SdoServer sdo_;
    cia402::Device device_;
    EmulatedEncoder encoder_;
    Epos2Homing homing_;
    canopen::NmtState nmt_ = canopen::NmtState::PreOperational;
    double processing_time_ = 0.0;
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
    bool referenced_ = false;
    bool internal_limit_ = false;  // the current setpoint was clamped
    std::uint16_t last_controlword_ = 0;
    std::int8_t last_mode_ = 0;
    double homing_current_ = 0.0;  // A, the homing loop's for this period
    double last_motor_angle_ = 0.0;
    std::array<Timed, kTransmitSlots> transmit_{};
    std::array<Latched, 4> latched_{};
    std::array<TpdoState, 4> tpdo_state_{};
    std::array<Scheduled, 8> scheduled_{};
};

}  // namespace exo::hal
