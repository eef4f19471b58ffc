#include "services/session/session_consumers.h"

#include <spdlog/spdlog.h>

#include "core/metrics/exercise_phase.h"
#include "core/runtime/telemetry_record.h"
#include "services/session/session_json.h"

namespace exo::services {

// The approach and the exercise with its pauses: what `replay` needs to reproduce the session.
bool replayable(const TelemetrySample& s) noexcept {
    const bool paused = s.state == SessionState::Pausing || s.state == SessionState::Paused;
    return s.t >= 0.0 ? s.state == SessionState::Running || paused
                      : s.state == SessionState::Approaching || paused;
}

SessionConsumers::SessionConsumers(const ConsumerOptions& o, hal::HardwareBackend& backend,
                                   SessionListener* listener)
    : options_(o),
      metrics_(o.period, o.delta, o.torque_limits),
      drift_(o.drift_from),
      listener_(listener) {
    if (!o.csv_path.empty()) csv_.emplace(o.csv_path, o.parameter_label, o.parameter_count);
    if (!o.can_log_path.empty()) {
        if (backend.frames == nullptr) {
            throw std::invalid_argument(
                "--can-log needs a CAN backend: --backend can-emulated or can:IFACE");
        }
        can_log_.emplace(o.can_log_path, backend.interface_name, *backend.frames);
    }
}

void SessionConsumers::onSample(const TelemetrySample& s) {
    const StepRecord r = toStepRecord(s);
    const bool exercise = isExerciseSample(s);
    if (exercise) {
        metrics_.onStep(r);
        drift_.onStep(r);
    }
    if (csv_ && (!options_.csv_exercise_only || replayable(s))) csv_->writeSample(s);
    if (can_log_) can_log_->onStep(r);
    if (listener_ != nullptr) listener_->onSample(s);
    clock_.onSample(s);
    takeTimedEvents();
}

void SessionConsumers::onEvent(const SessionEvent& e) {
    // Transitions are news; anything else (trips, faults, recording trouble) is a warning.
    if (e.code == EventCode::StateChanged || e.code == EventCode::SafeStateReached ||
        e.code == EventCode::BrakesReleased || e.code == EventCode::HoldReleased) {
        spdlog::info("t={:.3f} s {}", e.t, e.message.data());
    } else {
        spdlog::warn("t={:.3f} s {}: {}", e.t, toString(e.code), e.message.data());
    }
    if (listener_ != nullptr) listener_->onEvent(e);
    clock_.onEvent(e);
    takeTimedEvents();
}

void SessionConsumers::takeTimedEvents() {
    for (const TimedEvent& e : clock_.take()) {
        events_.push_back(eventToJson(e.event, &e.time));
        if (e.event.code == EventCode::StateChanged && !end_tau_) {
            const auto to = static_cast<SessionState>(static_cast<int>(e.event.values[1]));
            if (to == SessionState::Stopping || to == SessionState::Aborted) end_tau_ = e.time.tau;
        }
        if (listener_ != nullptr) listener_->onTimedEvent(e);
    }
}

void SessionConsumers::flushEvents() {
    clock_.flush();
    takeTimedEvents();
}

void SessionConsumers::close() {
    flushEvents();
    if (can_log_) can_log_->close();
    if (csv_) csv_->close();
}

}  // namespace exo::services
