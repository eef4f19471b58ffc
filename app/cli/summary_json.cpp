#include "app/cli/summary_json.h"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace exo::cli {
namespace {

nlohmann::json pair(const Vec2& v) { return nlohmann::json::array({v[0], v[1]}); }

nlohmann::json timeOrNull(double t) { return t < 0.0 ? nlohmann::json() : nlohmann::json(t); }

}  // namespace

nlohmann::json summaryToJson(const TrackingSummary& s, double delta, const Vec2& torque_limits) {
    nlohmann::json j;
    j["steps"] = s.steps;
    j["duration_s"] = s.duration;
    j["rms_error"] = pair(s.rms_error);
    j["rms_error_after_10s"] = pair(s.rms_error_after_settle);
    j["max_abs_error"] = pair(s.max_abs_error);
    j["max_abs_error_after_10s"] = pair(s.max_abs_error_after_settle);
    j["settling_time_s"] = {timeOrNull(s.settling_time[0]), timeOrNull(s.settling_time[1])};
    j["peak_abs_u"] = pair(s.peak_abs_u);
    j["torque_limit"] = pair(torque_limits);
    j["saturated_steps"] = s.saturated_steps;
    j["delta"] = delta;
    j["last_time_s_above_delta"] = timeOrNull(s.last_time_s_at_or_above_delta);
    j["peak_s_norm"] = s.peak_s_norm;
    j["peak_s_norm_after_10s"] = s.peak_s_norm_after_settle;
    j["peak_s_norm_after_8s"] = s.peak_s_norm_after_dead_zone_start;
    j["integral_s_norm"] = s.integral_s_norm;
    j["final_w_norm"] = s.final_w_norm;
    j["u_nn_share"] = {{"first_1s", s.model_share_first_second},
                       {"after_10s", s.model_share_after_settle}};
    return j;
}

void writeJsonFile(const std::string& path, const nlohmann::json& json) {
    std::ofstream out(path);
    out << json.dump(2) << '\n';
    out.close();
    if (!out) throw std::runtime_error(fmt::format("writing '{}' failed", path));
}

}  // namespace exo::cli
