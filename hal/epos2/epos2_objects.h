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

inline constexpr std::int8_t kCurrentMode = -3;
// Bit 31 of a PDO COB-ID entry: PDO not valid (disabled).
inline constexpr std::uint32_t kPdoDisabled = 0x80000000u;
// Transmission type 1: on every SYNC (TPDO) / applied at the next SYNC (RPDO).
inline constexpr std::uint8_t kTransmissionOnSync = 1;

// Our cycle: RPDO1 = controlword + current setpoint; TPDO1 = statusword + position;
// TPDO2 = velocity + current.
inline const canopen::PdoMapping kRpdo1Mapping{{kControlword, 0, 16},
                                               {kCurrentModeSetpoint, 0, 16}};
inline const canopen::PdoMapping kTpdo1Mapping{{kStatusword, 0, 16}, {kPositionActual, 0, 32}};
inline const canopen::PdoMapping kTpdo2Mapping{{kVelocityActual, 0, 32}, {kCurrentActual, 0, 16}};

}  // namespace exo::hal::epos2
