#pragma once
// The emulated EPOS2's object dictionary: only the entries this project uses (see
// epos2_objects.h), with the access rules and abort codes of the real drive where
// they matter (read-only objects, PDO mapping only while the PDO is disabled and the
// node pre-operational, mappable objects only). Measured values come from the drive.
#include <array>
#include <cstdint>

#include "hal/canopen/pdo_mapping.h"
#include "hal/canopen/sdo_server.h"

namespace exo::hal::epos2 {

struct PdoParameters {
    std::uint32_t cob_id = 0;
    std::uint8_t transmission = 255;
    canopen::PdoMapping mapping;
    std::array<std::uint32_t, canopen::PdoMapping::kMaxEntries> words{};  // sub 1..8 as written
    bool enabled() const noexcept { return (cob_id & 0x80000000u) == 0; }
};

// Values the drive computes; the dictionary reads them.
struct DriveValues {
    std::uint16_t statusword = 0;
    std::int32_t position = 0;  // counts
    std::int32_t velocity = 0;  // rpm
    std::int16_t current = 0;   // mA
};

class Epos2ObjectDictionary final : public canopen::ObjectAccess {
  public:
    explicit Epos2ObjectDictionary(int node);

    std::uint32_t read(std::uint16_t index, std::uint8_t subindex, std::uint8_t* bytes,
                       int& size) noexcept override;
    std::uint32_t write(std::uint16_t index, std::uint8_t subindex, const std::uint8_t* bytes,
                        int size) noexcept override;

    // PDO access to a mapped entry's raw value.
    bool readMapped(const canopen::PdoEntry& e, std::uint32_t& raw) noexcept;
    bool writeMapped(const canopen::PdoEntry& e, std::uint32_t raw) noexcept;

    DriveValues values;
    bool pre_operational = true;  // mapping changes are refused otherwise
    std::array<PdoParameters, 4> rpdo{};
    std::array<PdoParameters, 4> tpdo{};
    std::uint16_t controlword = 0;
    bool controlword_written = false;   // set on every write; the drive clears it
    std::int16_t current_setpoint = 0;  // mA
    std::int8_t mode = 0;
    std::uint16_t heartbeat_producer_ms = 0;
    std::uint32_t heartbeat_consumer = 0;
    std::uint8_t error_register = 0;

  private:
    std::uint32_t readValue(std::uint16_t index, std::uint8_t sub, std::uint32_t& value,
                            int& size) noexcept;
    std::uint32_t writePdo(std::array<PdoParameters, 4>& pdos, int n, bool mapping,
                           std::uint8_t sub, std::uint32_t value, int size, bool receive) noexcept;
    int node_;
};

}  // namespace exo::hal::epos2
