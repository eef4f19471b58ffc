#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "core/metrics/event_clock.h"

#include "core/metrics/event_clock.h"
#include "core/metrics/tracking_metrics.h"
#include "core/runtime/session_loop.h"
#include "core/runtime/session_types.h"
#include "hal/can/can_counters.h"

namespace exo::services {

// The JSON keys of a run summary (scripts read these names: keep them).
nlohmann::json summaryToJson(const TrackingSummary& s, double delta, const Vec2& torque_limits);
// {t, code, message[, joint]}: one event of a session.
// {t, tau, code, message[, joint][, phase, phase_elapsed][, stopped_by]}: t the session time (what
// joins the log), tau the exercise's clock (null when not known: an event stored before
// schema 11), the phase and its elapsed s where tau stands still, who asked for a stop.
nlohmann::json eventToJson(const SessionEvent& e, const EventTime* time = nullptr);
// {cycles, period_us, wakeup_latency_us, compute_us ({mean, p99, max}), overruns, ...}.
// The control gaps of a paced session: stalls, the longest, a histogram.
nlohmann::json controlGapJson(const ControlTimingFigures& figures);
nlohmann::json timingToJson(const SessionResult& r);
// The CAN backend's counters: frames_sent, frames_received, wrong_length, ...
nlohmann::json canCountersToJson(const hal::CanCounters& c);
// Writes to a temporary file then renames it: no half-written file on failure.
void writeJsonFile(const std::string& path, const nlohmann::json& json);

}  // namespace exo::services
