#pragma once
// The emulated bench's truth, which the master does not know and must find out the way
// it would on the real bench (hal/README.md, "The emulator's truth"): per joint the
// motor's wiring, the index pulse, the limit switches and the drive's serial number;
// the holding brakes' delays; the drives' SYNC-to-TPDO processing time; the posture the
// arm is in when the drives are powered on; the bus's bitrate; and what the drives hold
// in their non-volatile memory (the object dictionary's power-on values we chose where
// maxon's documentation is silent to us).
#include <array>
#include <cstdint>

#include "core/math/types.h"

namespace exo::hal {

struct EmulatedJointDevice {
    // Motor angle = polarity * gear_ratio * q (+1 or -1: how the motor is wired and
    // mounted). Position, velocity and current of the drive are the motor's.
    int polarity = 1;
    // The motor's two leads swapped at the drive: its current turns the motor against the
    // encoder's count (a wiring fault; the drive's current loop does not see it). A master
    // that trusts the encoder then pushes the wrong way: positive feedback.
    bool leads_swapped = false;
    // The index pulse's angle in the motor turn (rad, 0..2 pi, motor angle 0 at q = 0):
    // a fixed phase of the encoder disc. See the defaults' distances below.
    double index_angle = 0.0;
    // The limit switches sit this far inside the mechanical stops (PlantParams::stops):
    // input 1 is active at q <= stop min + low_inset (the joint's low end), input 2 at
    // q >= stop max - high_inset, whatever the motor's polarity (the physical wiring).
    double low_switch_inset = 0.06;   // rad
    double high_switch_inset = 0.06;  // rad
    std::uint32_t serial_number = 0;  // 0x1018 sub 4
};

struct EmulatedDevice {
    // Shoulder: +1; elbow: -1 (its motor turns the other way round), so a master that
    // assumes a direction is wrong on one joint. The index angles: from the edge of the
    // switch at the joint's low end, in the direction that leaves the switch, the next
    // index is 0.40 of a motor turn away on the shoulder and 0.45 on the elbow (and 0.67
    // and 0.20 from the high end's switches), with the default plant's stops and gears.
    std::array<EmulatedJointDevice, kJoints> joints{{{1, false, 0.6442, 0.06, 0.06, 0x3A6B1201u},
                                                     {-1, false, 4.8894, 0.06, 0.06, 0x3A6B1202u}}};
    // The holding brakes (spring-applied, released by their coil): time from the coil's
    // switching on to the brake free, and from its switching off to the brake holding.
    double brake_release_delay_s = 0.025;
    double brake_engage_delay_s = 0.012;
    // From a SYNC's reception to the drive queueing its synchronous TPDOs (the samples
    // are taken at the SYNC). maxon publishes no figure; 150 us is a typical SYNC-to-TPDO
    // latency of a CANopen slave whose PDO handling runs in a 100 us-class control
    // cycle (the EPOS2's current loop is 10 kHz), so two ticks plus the CAN controller.
    double processing_time_s = 150e-6;
    // Where the arm is when the drives are powered on: the paper's rest posture.
    Vec2 power_on_posture{0.0, 0.785};
    // The virtual bus (can-emulated); 0: untimed (frames arrive as they are sent).
    double bitrate = 1'000'000.0;

    // Power-on values of the drives' own parameters (their EEPROM as we chose it).
    // Motor data 0x6410: continuous and output current limits (mA; output = 2 x
    // continuous, maxon's habit); the hardware's own maximum is the plant's
    // actuator current_limit.
    std::uint16_t continuous_current_limit_ma = 5000;
    std::uint16_t output_current_limit_ma = 10000;
    // Digital inputs 0x2071 sub 4: the functionalities the drive acts on by itself at
    // power-on (bits 0, 1: the limit switches, once an input is configured as one).
    std::uint16_t input_execution_mask = 0x0003;
    // Normally open switches: the input is high (active, polarity 0) on the switch.
    bool limit_switches_normally_closed = false;
};

}  // namespace exo::hal
