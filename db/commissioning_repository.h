#pragma once
// The commissioning records of a station's devices (schema 10): what a homing found (the
// drives' identity and serial numbers, the checks, the parameters read back, as JSON from
// services/device), who did it and how they confirmed that nobody was in the device. The latest
// good record of a station's interface names the drives its sessions expect.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/connection.h"

namespace exo::db {

struct CommissioningRow {
    std::int64_t id = 0;
    std::string station;  // the station's name (the host name by default)
    std::string backend;  // "can:can0", "can-emulated"
    std::string created_at;
    std::int64_t user_id = 0;
    bool ok = false;
    std::string outcome;
    std::string no_patient_confirmed;  // how: "dialog", "prompt", "--no-patient", "--home"
    std::uint32_t shoulder_serial = 0;
    std::uint32_t elbow_serial = 0;
    std::string record_json;
};

void addCommissioning(Connection& c);  // the migration to schema 10

class CommissioningRepository {
  public:
    explicit CommissioningRepository(Connection& c) : c_(c) {}

    std::int64_t insert(const CommissioningRow& row);
    // The newest with ok set, for this station and backend.
    std::optional<CommissioningRow> latestGood(const std::string& station,
                                               const std::string& backend);
    // Newest first.
    std::vector<CommissioningRow> list(const std::string& station);

  private:
    Connection& c_;
};

}  // namespace exo::db
