#include "services/session/session_json.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "db/stop_cause.h"

namespace exo::services {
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

nlohmann::json eventToJson(const SessionEvent& e, const EventTime* time) {
    nlohmann::json j{{"t", e.t},
                     {"tau", time != nullptr ? nlohmann::json(time->tau) : nlohmann::json()},
                     {"code", toString(e.code)},
                     {"message", e.message.data()}};
    if (e.joint >= 0) j["joint"] = e.joint + 1;
    if (time != nullptr && time->phase != ClockPhase::Exercise) {
        j["phase"] = toString(time->phase);
        j["phase_elapsed"] = time->phase_elapsed;
    }
    if (e.code == EventCode::StopRequested) {
        const db::StopCause by = db::stopCauseOf(e.values[0]);
        if (by != db::StopCause::Unknown) j["stopped_by"] = std::string(db::toKey(by));
    }
    return j;
}

namespace {

nlohmann::json figures(const TimingFigures& f) {
    return {{"mean", f.mean}, {"p99", f.p99}, {"max", f.max}};
}

}  // namespace

// The gaps between two torque commands written (paced sessions; zeros when free-running).
nlohmann::json controlGapJson(const ControlTimingFigures& f) {
    static constexpr const char* kBins[] = {"<1", "1-2", "2-5", "5-10", "10-20", "20-50", ">=50"};
    nlohmann::json histogram = nlohmann::json::object();
    for (std::size_t i = 0; i < f.gap_histogram.size(); ++i)
        histogram[kBins[i]] = f.gap_histogram[i];
    return {{"stalls", f.stalls},
            {"long_gaps", f.long_gaps},
            {"longest_gap_ms", f.longest_gap_s * 1e3},
            {"worst_missed_share", f.worst_missed_share},
            {"gap_histogram_ms", histogram}};
}

nlohmann::json timingToJson(const SessionResult& r) {
    return {{"cycles", r.cycles},
            {"period_us", figures(r.period_us)},
            {"wakeup_latency_us", figures(r.wakeup_latency_us)},
            {"compute_us", figures(r.compute_us)},
            {"overruns", r.overruns},
            {"saturated_cycles", r.saturated_cycles},
            {"telemetry_dropped", r.telemetry_dropped},
            {"events_dropped", r.events_dropped},
            {"control_gap", controlGapJson(r.control_timing)}};
}

nlohmann::json canCountersToJson(const hal::CanCounters& c) {
    return {{"frames_sent", c.frames_sent},         {"frames_received", c.frames_received},
            {"wrong_length", c.wrong_length},       {"unknown_frames", c.unknown_frames},
            {"error_frames", c.error_frames},       {"queue_drops", c.queue_drops},
            {"missed_feedback", c.missed_feedback}, {"emcy", c.emcy}};
}

void writeJsonFile(const std::string& path, const nlohmann::json& json) {
    const std::string temporary = path + ".part";
    {
        std::ofstream out(temporary);
        out << json.dump(2) << '\n';
        out.close();
        if (!out) {
            std::remove(temporary.c_str());
            throw std::runtime_error(fmt::format("writing '{}' failed", path));
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::remove(temporary.c_str());
        throw std::runtime_error(fmt::format("writing '{}' failed", path));
    }
}

}  // namespace exo::services
