#include "services/station/station_check_record.h"

#include <nlohmann/json.hpp>

namespace exo::services {

std::int64_t storeStationCheck(db::Connection& c, const StationCheckResult& r,
                               std::optional<std::int64_t> user_id) {
    db::StationCheckRow row;
    row.station = r.station;
    row.checked_at = r.checked_at;
    row.user_id = user_id;
    row.backend = r.backend;
    row.ok = r.ok();
    row.wakeup_p99_us = r.wakeupP99Us();
    row.longest_gap_ms = r.longestGapMs();
    row.realtime = r.loop.setup.fifo();
    row.memory_locked = r.loop.setup.memory_locked;
    row.result_json = r.toJson().dump();
    return db::StationCheckRepository(c).insert(row);
}

std::optional<StoredStationCheck> latestStationCheck(db::Connection& c,
                                                     const std::string& station) {
    auto row = db::StationCheckRepository(c).latest(station);
    if (!row) return std::nullopt;
    StoredStationCheck out;
    out.row = std::move(*row);
    const nlohmann::json j = nlohmann::json::parse(out.row.result_json, nullptr, false);
    if (j.is_object()) {
        out.findings = findingsFromJson(j.value("findings", nlohmann::json::array()));
        if (j.contains("realtime") && j["realtime"].is_object()) {
            out.priority = j["realtime"].value("priority", 0);
            if (j["realtime"].contains("advice") && j["realtime"]["advice"].is_string())
                out.scheduling_advice = j["realtime"]["advice"].get<std::string>();
        }
    }
    return out;
}

}  // namespace exo::services
