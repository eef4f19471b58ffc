#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "core/metrics/tracking_metrics.h"

namespace exo::cli {

// The JSON keys of a run summary (scripts read these names: keep them).
nlohmann::json summaryToJson(const TrackingSummary& s, double delta, const Vec2& torque_limits);
void writeJsonFile(const std::string& path, const nlohmann::json& json);

}  // namespace exo::cli
