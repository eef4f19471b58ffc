#include "services/station/station_check.h"

#include <chrono>
#include <stdexcept>

#include <fmt/format.h>

#include "core/model/plant_params.h"
#include "db/station_name.h"
#include "db/utc_time.h"
#include "services/session/config_file.h"
#include "services/session/run_request.h"

namespace exo::services {
namespace {

void judgeTiming(StationCheckResult& r) {
    const double gap = r.loop.gaps.longest_gap_s;
    if (gap > r.max_control_gap_s) {
        r.findings.push_back({StationFinding::LongGap, gap, r.max_control_gap_s, -1, {}});
    } else if (gap > r.stall_warning_s) {
        r.findings.push_back({StationFinding::Stall, gap, r.stall_warning_s, -1, {}});
    }
}

void judgeRealtime(StationCheckResult& r) {
    const LoopThreadSetup& s = r.loop.setup;
    if (!s.fifo()) {
        r.findings.push_back({StationFinding::NoRealtime, 0.0, 0.0, -1, s.scheduling_refused});
    }
    if (!s.memory_locked) {
        r.findings.push_back({StationFinding::MemoryNotLocked, static_cast<double>(s.locked_bytes),
                              0.0, -1, s.lock_refused});
    }
}

nlohmann::json figures(const TimingFigures& f) {
    return {{"mean", f.mean}, {"p99", f.p99}, {"max", f.max}};
}

}  // namespace

void parseStationInjection(const std::string& text, StationCheckOptions& o) {
    const auto at = text.find('@');
    double ms = -1.0, s = -1.0;
    if (at != std::string::npos && text.rfind("stall:", 0) == 0) {
        ms = parseNumberText(text.substr(6, at - 6)).value_or(-1.0);
        s = parseNumberText(text.substr(at + 1)).value_or(-1.0);
    }
    if (!(ms > 0.0) || ms > 10000.0 || !(s >= 0.0)) {
        throw std::invalid_argument(fmt::format(
            "--inject '{}': the station check takes stall:MS@SECONDS (the loop held MS ms, 0 to "
            "10000, at S s into the check), e.g. stall:60@2",
            text));
    }
    o.stall_hold_s = ms * 1e-3;
    o.stall_at_s = s;
}

void checkStationOptions(const StationCheckOptions& o) {
    if (!(o.duration > 0.0) || o.duration > 3600.0) {
        throw std::invalid_argument(
            fmt::format("--duration {}: the check runs 0 to 3600 s (default 10)", o.duration));
    }
    const bool can =
        o.backend == "can-emulated" || (o.backend.rfind("can:", 0) == 0 && o.backend.size() > 4);
    if (!o.backend.empty() && o.backend != "sim" && !can) {
        throw std::invalid_argument(fmt::format(
            "--backend {}: the station check asks can:IFACE (e.g. can:can0) or can-emulated",
            o.backend));
    }
}

StationCheckResult runStationCheck(const StationCheckOptions& o) {
    checkStationOptions(o);
    const bool can = o.backend == "can-emulated" || o.backend.rfind("can:", 0) == 0;  // checked
    const ConfigFile config = readConfigFile(o.config_path);
    const SessionParams& session = config.session;
    StationCheckResult r;
    r.station = db::stationName();
    r.backend = can ? o.backend : std::string();
    r.duration_s = o.duration;
    r.stall_warning_s = session.safety.stall_warning;
    r.max_control_gap_s = session.safety.max_control_gap;
    // The CAN part first: a bus that is not there is said in a moment, not after the loop.
    if (can) r.can = checkCan(o.backend, o.drives_path, o.station_backend.get(), r.findings);
    BareLoopOptions bare;
    bare.duration = o.duration;
    bare.period = session.period;
    bare.wake_spin_us = session.wake_spin_us;
    bare.priority = session.realtime_priority;
    bare.limits = session.safety;
    bare.stall_at_s = o.stall_at_s;
    bare.stall_hold_s = o.stall_hold_s;
    bare.cancel = o.cancel;
    r.loop = runBareLoop(bare);
    r.checked_at = db::isoUtc(std::chrono::system_clock::now());
    std::vector<Finding> can_findings = std::move(r.findings);
    r.findings.clear();
    judgeTiming(r);
    judgeRealtime(r);
    r.findings.insert(r.findings.end(), can_findings.begin(), can_findings.end());
    return r;
}

nlohmann::json StationCheckResult::toJson() const {
    nlohmann::json j;
    j["command"] = "station check";
    j["station"] = station;
    j["checked_at"] = checked_at;
    j["duration_s"] = duration_s;
    j["timing"] = {{"wakeup_p99_us", wakeupP99Us()},
                   {"longest_gap_ms", longestGapMs()},
                   {"ok", timingOk()},
                   {"stall_warning_ms", stall_warning_s * 1e3},
                   {"max_control_gap_ms", max_control_gap_s * 1e3},
                   {"stalls", loop.gaps.stalls},
                   {"long_gaps", loop.gaps.long_gaps},
                   {"overruns", loop.overruns},
                   {"cycles", loop.cycles},
                   {"wakeup_latency_us", figures(loop.wakeup_latency_us)},
                   {"period_us", figures(loop.period_us)}};
    const LoopThreadSetup& s = loop.setup;
    j["realtime"] = {{"scheduling", s.fifo() ? "SCHED_FIFO" : "SCHED_OTHER"},
                     {"priority", s.priority},
                     {"priority_asked", s.asked},
                     {"memory_locked", s.memory_locked},
                     {"locked_bytes", s.locked_bytes},
                     {"setup", s.text()}};
    const std::string advice = realtimeAdviceText(s.grant);
    j["realtime"]["advice"] = advice.empty() ? nlohmann::json() : nlohmann::json(advice);
    j["can"] = can ? can->toJson() : nlohmann::json();
    j["findings"] = findingsToJson(findings);
    j["ok"] = ok();
    return j;
}

}  // namespace exo::services
