#pragma once
// The EPOS2 object dictionary entries this project uses (maxon EPOS2 firmware
// specification; DESIGN.md section 6) and the PDO layout of our cycle.
#include <cstdint>

#include "hal/canopen/pdo_mapping.h"

namespace exo::hal::epos2 {

inline constexpr std::uint16_t kDeviceType = 0x1000;         // UINT32
inline constexpr std::uint16_t kErrorRegister = 0x1001;      // UINT8
inline constexpr std::uint16_t kDeviceName = 0x1008;         // VISIBLE_STRING
inline constexpr std::uint16_t kConsumerHeartbeat = 0x1016;  // sub 1: UINT32 node<<16 | ms
inline constexpr std::uint16_t kProducerHeartbeat = 0x1017;  // UINT16 ms, 0 = off (default)
inline constexpr std::uint16_t kRpdoCommunication = 0x1400;  // +n, sub 1 COB-ID, sub 2 type
inline constexpr std::uint16_t kRpdoMapping = 0x1600;        // +n, sub 0 count, sub 1.. words
inline constexpr std::uint16_t kTpdoCommunication = 0x1800;
inline constexpr std::uint16_t kTpdoMapping = 0x1A00;
inline constexpr std::uint16_t kCurrentModeSetpoint = 0x2030;      // INT16 mA, mappable
inline constexpr std::uint16_t kControlword = 0x6040;              // UINT16
inline constexpr std::uint16_t kStatusword = 0x6041;               // UINT16
inline constexpr std::uint16_t kModesOfOperation = 0x6060;         // INT8
inline constexpr std::uint16_t kModesOfOperationDisplay = 0x6061;  // INT8
inline constexpr std::uint16_t kPositionActual = 0x6064;           // INT32 counts (quadrature)
inline constexpr std::uint16_t kVelocityActual = 0x606C;           // INT32 rpm (motor)
inline constexpr std::uint16_t kCurrentActual = 0x6078;            // INT16 mA

// Identity and versions (read at set-up, kept in the commissioning record).
inline constexpr std::uint16_t kIdentity = 0x1018;  // sub 1 vendor, 2 product, 3 revision, 4 serial
inline constexpr std::uint16_t kVersion = 0x2003;   // sub 1 software, 2 hardware, 3/4 application
// Digital inputs: 0x2070 sub n = the functionality of input n (kInputFunction*); 0x2071 sub 1
// the functionalities' state (UINT16, TPDO-mappable), sub 2 mask, sub 3 polarity (1 =
// active low), sub 4 execution mask (the functionalities the drive acts on itself: a limit
// switch in it faults the drive).
inline constexpr std::uint16_t kDigitalInputConfiguration = 0x2070;
inline constexpr std::uint16_t kDigitalInputFunctionalities = 0x2071;
// Digital outputs: 0x2079 sub n = the functionality of output n (kOutputFunction*); 0x2078 sub
// 1 the functionalities' state (UINT16, RPDO-mappable), sub 2 mask, sub 3 polarity.
inline constexpr std::uint16_t kDigitalOutputFunctionalities = 0x2078;
inline constexpr std::uint16_t kDigitalOutputConfiguration = 0x2079;
inline constexpr std::uint16_t kCurrentThresholdForHoming = 0x2080;  // UINT16 mA
inline constexpr std::uint16_t kHomePosition = 0x2081;               // INT32 counts
inline constexpr std::uint16_t kQuickStopOptionCode = 0x605A;        // INT16
inline constexpr std::uint16_t kMaxFollowingError = 0x6065;          // UINT32 counts
inline constexpr std::uint16_t kHomeOffset = 0x607C;                 // INT32 counts
inline constexpr std::uint16_t kSoftwarePositionLimit = 0x607D;      // sub 1 min, 2 max: INT32
inline constexpr std::uint16_t kHomingMethod = 0x6098;               // INT8
inline constexpr std::uint16_t kHomingSpeeds =
    0x6099;  // sub 1 switch search, 2 zero search: UINT32 rpm
inline constexpr std::uint16_t kHomingAcceleration = 0x609A;  // UINT32 rpm/s
// 0x6410 motor data: sub 1 continuous current limit (UINT16 mA), sub 2 output current limit
// (UINT16 mA: current mode clamps its setpoint to it), sub 3 pole pairs (UINT8), sub 4 max
// speed in current mode (UINT32 rpm), sub 5 thermal time constant of the winding (UINT16, 0.1 s).
inline constexpr std::uint16_t kMotorData = 0x6410;

inline constexpr std::int8_t kCurrentMode = -3;
inline constexpr std::int8_t kHomingMode = 6;

// Homing methods (0x6098) of the EPOS2.
inline constexpr std::int8_t kHomingNegativeLimitSwitchAndIndex = 1;
inline constexpr std::int8_t kHomingPositiveLimitSwitchAndIndex = 2;
inline constexpr std::int8_t kHomingCurrentThresholdPositiveAndIndex = -1;
inline constexpr std::int8_t kHomingCurrentThresholdNegativeAndIndex = -2;
inline constexpr std::int8_t kHomingIndexNegative = 33;
inline constexpr std::int8_t kHomingIndexPositive = 34;
inline constexpr std::int8_t kHomingActualPosition = 35;  // home = where the motor is

// Digital input functionalities (0x2070 values; bit n of 0x2071 sub 1..4).
inline constexpr std::uint16_t kInputFunctionNegativeLimitSwitch = 0;
inline constexpr std::uint16_t kInputFunctionPositiveLimitSwitch = 1;
inline constexpr std::uint16_t kInputFunctionHomeSwitch = 2;
// Digital output functionalities (0x2079 values; bit n of 0x2078 sub 1..3).
inline constexpr std::uint16_t kOutputFunctionReadyFault = 0;
inline constexpr std::uint16_t kOutputFunctionGeneralPurposeA = 15;
// Our wiring: output 1 (general purpose A) switches the holding brake's coil (energised:
// released), in series with output 2 (ready/fault): a drive in Fault, or without power,
// engages the brake by itself.
inline constexpr std::uint16_t kBrakeReleaseBit = 1u << kOutputFunctionGeneralPurposeA;
inline constexpr std::uint16_t kReadyBit = 1u << kOutputFunctionReadyFault;

// Statusword bits beyond the CiA 402 state (EPOS2 firmware specification).
inline constexpr std::uint16_t kStatusTargetReached = 1u << 10;
inline constexpr std::uint16_t kStatusInternalLimit = 1u << 11;
inline constexpr std::uint16_t kStatusHomingAttained = 1u << 12;  // homing mode only
inline constexpr std::uint16_t kStatusHomingError = 1u << 13;     // homing mode only
inline constexpr std::uint16_t kStatusReferenced = 1u << 15;      // position referenced to home
// Controlword bits beyond the state commands.
inline constexpr std::uint16_t kControlHomingStart = 1u << 4;  // homing mode: rising edge starts
inline constexpr std::uint16_t kControlHalt = 1u << 8;

// EMCY error codes of the EPOS2 beyond CiA 301's (emcy.h has the common ones).
inline constexpr std::uint16_t kEmcyNegativeLimitSwitch = 0xFF06;
inline constexpr std::uint16_t kEmcyPositiveLimitSwitch = 0xFF07;
inline constexpr std::uint16_t kEmcySoftwarePositionLimit = 0xFF09;
// PDO communication objects' sub-indices beyond COB-ID and type (TPDOs only).
inline constexpr std::uint8_t kPdoInhibitTime = 3;  // UINT16, 100 us
inline constexpr std::uint8_t kPdoEventTimer = 5;   // UINT16, ms (0: off)
// Bit 31 of a PDO COB-ID entry: PDO not valid (disabled).
inline constexpr std::uint32_t kPdoDisabled = 0x80000000u;
// Transmission type 1: on every SYNC (TPDO) / applied at the next SYNC (RPDO).
inline constexpr std::uint8_t kTransmissionOnSync = 1;

// Transmission type 255: asynchronous (an RPDO is applied on arrival; a TPDO goes out when a
// mapped value changes, no sooner than its inhibit time, 0x180n sub 3 in 100 us).
inline constexpr std::uint8_t kTransmissionAsync = 255;

// Our cycle (hal/README.md). RPDO1, synchronous (type 1, applied at the next SYNC): the current
// setpoint. RPDO2, asynchronous (type 255, applied on arrival): the controlword and the
// digital outputs (the brake), sent when they change: enable, brake, stops.
// TPDOs on every SYNC, in one of two mappings (drives.yaml `pdo_mapping`):
//   classic: TPDO1 = statusword + position, TPDO2 = velocity + current (4 frames a cycle);
//   compact: TPDO1 = statusword + position + current (8 bytes, 2 frames a cycle; the master
//            derives the velocity from the position).
// TPDO3, asynchronous: the digital inputs' functionalities (the limit switches), on change.
inline const canopen::PdoMapping kRpdo1SetpointMapping{{kCurrentModeSetpoint, 0, 16}};
inline const canopen::PdoMapping kRpdo2Mapping{{kControlword, 0, 16},
                                               {kDigitalOutputFunctionalities, 1, 16}};
inline const canopen::PdoMapping kTpdo1Mapping{{kStatusword, 0, 16}, {kPositionActual, 0, 32}};
inline const canopen::PdoMapping kTpdo2Mapping{{kVelocityActual, 0, 32}, {kCurrentActual, 0, 16}};
inline const canopen::PdoMapping kTpdo1CompactMapping{
    {kStatusword, 0, 16}, {kPositionActual, 0, 32}, {kCurrentActual, 0, 16}};
inline const canopen::PdoMapping kTpdo3Mapping{{kDigitalInputFunctionalities, 1, 16}};
// The cycle before the synchronous/asynchronous split (controlword + setpoint on one RPDO),
// until the master moves to the layout above.
inline const canopen::PdoMapping kRpdo1Mapping{{kControlword, 0, 16},
                                               {kCurrentModeSetpoint, 0, 16}};

}  // namespace exo::hal::epos2
