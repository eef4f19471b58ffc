#pragma once
// The emulated EPOS2's object dictionary: only the entries this project uses (see
// epos2_objects.h), with the access rules and abort codes of the real drive where
// they matter (read-only objects, PDO mapping only while the PDO is disabled and the
// node pre-operational, mappable objects only, value ranges). Measured values come from
// the drive. Construction gives the power-on state (the drive's stored parameters as
// the EmulatedDevice says; PDOs all disabled and unmapped, heartbeats off, mode 0).
// The communication objects (PDOs, heartbeats: epos2_object_dictionary.cpp) and the
// device's (identity, I/O, homing, motor data, limits: epos2_device_objects.cpp).
#include <array>
#include <cstdint>
#include <limits>

#include "hal/canopen/pdo_mapping.h"
#include "hal/canopen/sdo_server.h"
#include "hal/epos2/emulated_device.h"

namespace exo::hal::epos2 {

struct PdoParameters {
    std::uint32_t cob_id = 0;
    std::uint8_t transmission = 255;
    std::uint16_t inhibit_100us = 0;   // TPDO sub 3
    std::uint16_t event_timer_ms = 0;  // TPDO sub 5 (0: off)
    canopen::PdoMapping mapping;
    std::array<std::uint32_t, canopen::PdoMapping::kMaxEntries> words{};  // sub 1..8 as written
    bool enabled() const noexcept { return (cob_id & 0x80000000u) == 0; }
    bool synchronous() const noexcept { return transmission <= 240; }
    bool asynchronous() const noexcept { return transmission >= 254; }
};

// Values the drive computes; the dictionary reads them.
struct DriveValues {
    std::uint16_t statusword = 0;
    std::int32_t position = 0;  // counts
    std::int32_t velocity = 0;  // rpm
    std::int16_t current = 0;   // mA
    std::uint16_t inputs = 0;   // 0x2071 sub 1: the functionalities' state
};

inline constexpr int kDigitalInputs = 6;   // 0x2070 sub 1..6
inline constexpr int kDigitalOutputs = 5;  // 0x2079 sub 1..5

struct DigitalInputs {
    // Power-on: general purpose A..F (15..10), nothing a limit switch.
    std::array<std::uint16_t, kDigitalInputs> function{15, 14, 13, 12, 11, 10};
    std::uint16_t mask = 0xFFFF;  // sub 2: shown in sub 1
    std::uint16_t polarity = 0;   // sub 3: 1 = active low
    std::uint16_t execution = 0;  // sub 4: the drive acts on it
};

struct DigitalOutputs {
    // Power-on: general purpose A..E (15..11); output 2 is not yet ready/fault.
    std::array<std::uint16_t, kDigitalOutputs> function{15, 14, 13, 12, 11};
    std::uint16_t state = 0;      // 0x2078 sub 1
    std::uint16_t mask = 0xFFFF;  // sub 2: 0 = the functionality's output is off
    std::uint16_t polarity = 0;   // sub 3: 1 = inverted
};

struct HomingParameters {
    std::int8_t method = 7;  // EPOS2 power-on: not one we emulate; the master writes it
    std::uint32_t switch_search_rpm = 100;
    std::uint32_t zero_search_rpm = 10;
    std::uint32_t acceleration_rpm_s = 1000;
    std::int32_t home_offset = 0;              // 0x607C
    std::uint16_t current_threshold_ma = 500;  // 0x2080
    std::int32_t home_position = 0;            // 0x2081
};

struct MotorData {
    std::uint16_t continuous_current_ma = 5000;
    std::uint16_t output_current_ma = 10000;
    std::uint8_t pole_pairs = 1;
    std::uint32_t max_speed_rpm = 25000;
    std::uint16_t thermal_time_constant = 400;  // 0.1 s
};

class Epos2ObjectDictionary final : public canopen::ObjectAccess {
  public:
    // The default device's power-on state; serial number per node.
    explicit Epos2ObjectDictionary(int node);
    Epos2ObjectDictionary(int node, const EmulatedDevice& device, int joint);

    std::uint32_t read(std::uint16_t index, std::uint8_t subindex, std::uint8_t* bytes,
                       int& size) noexcept override;
    std::uint32_t write(std::uint16_t index, std::uint8_t subindex, const std::uint8_t* bytes,
                        int size) noexcept override;

    // PDO access to a mapped entry's raw value.
    bool readMapped(const canopen::PdoEntry& e, std::uint32_t& raw) noexcept;
    bool writeMapped(const canopen::PdoEntry& e, std::uint32_t raw) noexcept;
    // The communication objects (0x1000..0x1FFF) back to their power-on values (NMT
    // reset communication).
    void resetCommunication() noexcept;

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

    std::uint32_t vendor_id = 0x000000FB;  // maxon motor
    std::uint32_t product_code = 375711;   // EPOS2 70/10's order number
    std::uint32_t revision = 0x00010000;
    std::uint32_t serial_number = 0;
    std::uint16_t software_version = 0x2126;
    std::uint16_t hardware_version = 0x6220;
    std::uint16_t application_number = 0;
    std::uint16_t application_version = 0;
    DigitalInputs inputs;
    DigitalOutputs outputs;
    HomingParameters homing;
    MotorData motor;
    std::uint32_t max_following_error = 2000;  // counts: stored (no position loop here)
    std::int16_t quick_stop_option = 2;        // quick stop ramp, then switch on disabled
    std::int32_t position_limit_min = std::numeric_limits<std::int32_t>::min();
    std::int32_t position_limit_max = std::numeric_limits<std::int32_t>::max();

  private:
    std::uint32_t readValue(std::uint16_t index, std::uint8_t sub, std::uint32_t& value,
                            int& size) noexcept;
    std::uint32_t writeValue(std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                             int size) noexcept;
    std::uint32_t readPdo(std::uint16_t index, std::uint8_t sub, std::uint32_t& value,
                          int& size) noexcept;
    std::uint32_t writePdo(std::array<PdoParameters, 4>& pdos, int n, bool mapping,
                           std::uint8_t sub, std::uint32_t value, int size, bool receive) noexcept;
    // epos2_device_objects.cpp: kAbortNoObject when the index is not one of them.
    std::uint32_t readDevice(std::uint16_t index, std::uint8_t sub, std::uint32_t& value,
                             int& size) noexcept;
    std::uint32_t writeDevice(std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                              int size) noexcept;
    int node_;
};

// PDO-mappable objects and their widths (bits; 0: not mappable that way).
int tpdoMappableBits(std::uint16_t index, std::uint8_t sub) noexcept;
int rpdoMappableBits(std::uint16_t index, std::uint8_t sub) noexcept;

}  // namespace exo::hal::epos2
