#pragma once
// Faults the EPOS2 emulator (and the emulated bus) can be told to produce, by the names
// the runtime exposes as --inject NAME@SECONDS.
#include <optional>
#include <string_view>

namespace exo::hal {

enum class EmulatedFault {
    HeartbeatLoss,       // the drive stops sending heartbeats (PDOs go on)
    EmcyOverCurrent,     // EMCY 0x2310, then Fault
    EmcyFollowingError,  // EMCY 0x8611, then Fault
    DriveFault,          // Fault in the statusword only (its EMCY lost)
    SyncSilence,         // stops answering SYNC: no more TPDOs (heartbeats go on)
    CorruptFrame,        // one cycle: TPDO1 with a wrong length and a frame on an unused COB-ID
    EncoderJump,         // the position jumps by a quarter turn of the joint
    BusOff,              // the bus goes bus-off (acts on the network, not on a drive)
    PowerCycle,          // the drive loses its supply and boots again: position from 0,
                         // home lost, its object dictionary at power-on, boot-up message
};

inline constexpr EmulatedFault kAllEmulatedFaults[] = {
    EmulatedFault::HeartbeatLoss, EmulatedFault::EmcyOverCurrent, EmulatedFault::EmcyFollowingError,
    EmulatedFault::DriveFault,    EmulatedFault::SyncSilence,     EmulatedFault::CorruptFrame,
    EmulatedFault::EncoderJump,   EmulatedFault::BusOff,          EmulatedFault::PowerCycle};
inline constexpr int kEmulatedFaultCount =
    static_cast<int>(sizeof(kAllEmulatedFaults) / sizeof(kAllEmulatedFaults[0]));

constexpr std::string_view faultName(EmulatedFault f) {
    switch (f) {
        case EmulatedFault::HeartbeatLoss:
            return "heartbeat-loss";
        case EmulatedFault::EmcyOverCurrent:
            return "emcy-overcurrent";
        case EmulatedFault::EmcyFollowingError:
            return "emcy-following-error";
        case EmulatedFault::DriveFault:
            return "drive-fault";
        case EmulatedFault::SyncSilence:
            return "sync-silence";
        case EmulatedFault::CorruptFrame:
            return "corrupt-frame";
        case EmulatedFault::EncoderJump:
            return "encoder-jump";
        case EmulatedFault::BusOff:
            return "bus-off";
        case EmulatedFault::PowerCycle:
            return "power-cycle";
    }
    return "";
}

constexpr std::optional<EmulatedFault> parseFaultName(std::string_view name) {
    for (EmulatedFault f : kAllEmulatedFaults) {
        if (faultName(f) == name) return f;
    }
    return std::nullopt;
}

}  // namespace exo::hal
