#pragma once
// Everything that reads a session's telemetry and events, in one place: the metrics and
// the parameter drift (over the exercise itself, not the return to rest), the CSV, the
// CAN log, the event list and its log lines, and the caller's listener. Fed on one
// thread, the session's supervising one (services/session/recording_feed.h), whether the
// session is recorded or not.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/telemetry_csv.h"
#include "core/metrics/event_clock.h"
#include "core/metrics/parameter_drift.h"
#include "core/metrics/tracking_metrics.h"
#include "hal/can/candump_log.h"
#include "hal/hardware_backend.h"
#include "services/session/session_listener.h"

namespace exo::services {

struct ConsumerOptions {
    double period = 0.001;
    double delta = 0.2;  // the dead zone of ||s||, for the metrics
    Vec2 torque_limits = Vec2::Zero();
    double drift_from = 10.0;
    std::string csv_path;            // empty: no CSV
    bool csv_exercise_only = false;  // `simulate`: one row per step of the exercise
    std::string parameter_label = "theta";
    int parameter_count = 0;
    std::string can_log_path;  // empty: no CAN log
};

class SessionConsumers {
  public:
    SessionConsumers(const ConsumerOptions& options, hal::HardwareBackend& backend,
                     SessionListener* listener);

    void onSample(const TelemetrySample& s);
    void onEvent(const SessionEvent& e);
    // The events still waiting for their sample, timed by the last one (the session is over).
    void flushEvents();
    // Files closed (throws when one could not be written), after flushEvents().
    void close();

    TrackingSummary summary() const { return metrics_.summary(); }
    std::vector<double> parameterDrift() const { return drift_.ratePerSecond(); }
    // {t, tau, code, message[, joint][, phase, phase_elapsed]}: eventToJson's, with the clock.
    const nlohmann::json& events() const { return events_; }
    // tau where the exercise ended (the stop, the end, an abort); none while it goes on.
    std::optional<double> exerciseEndTau() const { return end_tau_; }

  private:
    ConsumerOptions options_;
    TrackingMetrics metrics_;
    ParameterDrift drift_;
    std::optional<TelemetryCsvWriter> csv_;
    std::optional<hal::CandumpWriter> can_log_;
    void takeTimedEvents();

    SessionListener* listener_;
    EventClock clock_;
    nlohmann::json events_ = nlohmann::json::array();
    std::optional<double> end_tau_;
};

}  // namespace exo::services
