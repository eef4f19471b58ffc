#pragma once
// Runs a session, the one way every caller does (`simulate`, `run`, `session run`, the
// GUI): the chosen hardware, the supervised SessionLoop on its real-time thread (paced,
// or free-running as fast as the consumers allow), the consumers drained at one rate,
// a smooth stop when recording fails, the result. Blocking: the GUI calls it from a
// worker thread and follows it through SessionControl and a SessionListener.
#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/control/controller.h"
#include "core/metrics/tracking_metrics.h"
#include "core/runtime/session_loop.h"
#include "db/audit_user.h"
#include "db/database.h"
#include "db/impedance_repository.h"
#include "hal/hardware_backend.h"
#include "services/device/commissioning.h"
#include "services/session/impedance_not_estimated.h"
#include "services/session/run_request.h"
#include "services/session/session_control.h"
#include "services/session/session_listener.h"
#include "services/session/session_recording.h"
#include "services/session/stored_run.h"

namespace exo::services {

// How often the service drains telemetry and events, beats the loop's watchdog and looks
// at the recorder: one rate for every session.
inline constexpr std::chrono::milliseconds kDrainInterval{10};

struct SessionOptions {
    std::string command = "run";          // who runs it, for messages
    std::string backend = "sim";          // sim, can-emulated, can:IFACE
    std::string drives_path;              // CAN backends: a drive config instead of the plant's
    std::string can_log_path;             // CAN backends: every frame, candump format
    bool realtime = false;                // paced by the wall clock; else free-running
    std::vector<std::string> injections;  // NAME@SECONDS
    std::string csv_path;
    bool csv_exercise_only = false;  // one row per step of the exercise (replayable)
    // Who runs a recorded session (accounts::auditUser of the logged-in actor): its row and
    // its audit rows name them.
    db::AuditUser user;
    // CAN backends: commission the device first on the same drives (the direction check, the
    // homing, the move to rest: services/device/commissioning.h), as `--home` asks.
    bool home = false;
    // can-emulated: where the emulated arm is when its drives power up (rad); none: the
    // paper's rest posture.
    std::optional<Vec2> power_on_posture;
    // A backend the caller holds (the GUI's bench, commissioning's move to rest) instead of a
    // new one; its hardware is configured again by the session.
    std::shared_ptr<hal::HardwareBackend> station_backend;
    // can:IFACE: the commissioned drives' serial numbers (0: not checked).
    std::array<std::uint32_t, kJoints> expected_serials{};
};

struct SessionReport {
    SessionResult loop;       // final state, cycles, timing, the abort event
    TrackingSummary summary;  // over the exercise itself
    double delta = 0.0;
    Vec2 torque_limits = Vec2::Zero();
    std::vector<double> parameter_drift;
    std::vector<double> final_parameters;
    nlohmann::json events = nlohmann::json::array();
    nlohmann::json can;  // the CAN backend's counters; null on the simulator
    double wall_time_s = 0.0;
    std::string realtime_setup;
    // The same as data (paced sessions): SCHED_FIFO priority obtained (0: normal scheduling)
    // and whether the loop's memory was locked; the session row's timing keeps both.
    int realtime_priority = 0;
    bool memory_locked = false;
    std::string end_reason;  // in plain words (English)
    db::EndCause end_cause;  // the same as data, for the GUI and the reports to word
    // Completed, stopped (the therapist's Stop), ended_early (a fault, or a stop the
    // application made itself) or aborted: services/session/session_ending.h.
    db::SessionStatus status = db::SessionStatus::Completed;
    db::ExerciseTime exercise;  // tau delivered against planned, s
    bool assessment = false;    // the passive stretch assessment (its fixed-gain controller)
    // An assessment's segments as it ran them (where each stretch ended, and why).
    std::vector<AssessmentSegment> segments;
    double planned = 0.0;  // the exercise's planned length at the end, s
    std::optional<CommissioningRecord> commissioning;  // --home: what the homing found

    bool aborted() const noexcept { return loop.aborted; }
    // The run's JSON: the summary keys, final_state, events, timing, can, ...
    nlohmann::json toJson(const ResolvedRun& run, const SessionOptions& options,
                          const Controller& controller) const;
};

// Throws std::invalid_argument / std::runtime_error when the session cannot start (an
// unknown backend, a bad injection, drives not ready, the arm not at the start posture).
SessionReport runSession(const ResolvedRun& run, Controller& controller,
                         const SessionOptions& options, SessionControl& control,
                         SessionListener* listener = nullptr);

struct RecordedReport {
    SessionReport session;
    RecordedSession recorded;
    // The joint impedance fitted from its log and stored (services/impedance's
    // runRecordedSessionAndEstimate fills these; runRecordedSession leaves them empty).
    std::optional<db::StoredImpedance> impedance;
    ImpedanceNotEstimated impedance_not_estimated;  // why none, when none
};

// The same session recorded in the database: its row, the 1 kHz log, events, metrics,
// the learned weights it starts from (`weights`) and those it learned.
RecordedReport runRecordedSession(db::Database& database, const StoredRun& stored,
                                  const db::WeightsChoice& weights, Controller& controller,
                                  const SessionOptions& options, SessionControl& control,
                                  SessionListener* listener = nullptr);

// What ran, as YAML: the choices that shape the run and the config file's text.
std::string configSnapshot(const ResolvedRun& run, const SessionOptions& options);

}  // namespace exo::services
