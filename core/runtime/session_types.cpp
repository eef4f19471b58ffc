#include "core/runtime/session_types.h"

namespace exo {

const char* toString(SessionState state) noexcept {
    switch (state) {
        case SessionState::Idle:
            return "idle";
        case SessionState::Preparing:
            return "preparing";
        case SessionState::Running:
            return "running";
        case SessionState::Pausing:
            return "pausing";
        case SessionState::Paused:
            return "paused";
        case SessionState::Stopping:
            return "stopping";
        case SessionState::Completed:
            return "completed";
        case SessionState::Aborted:
            return "aborted";
        case SessionState::Approaching:
            return "approaching";
        case SessionState::EndedEarly:
            return "ended_early";
    }
    return "unknown";
}

const char* toString(EventCode code) noexcept {
    switch (code) {
        case EventCode::StateChanged:
            return "state_changed";
        case EventCode::SafeStateReached:
            return "safe_state_reached";
        case EventCode::StopRequested:
            return "stop_requested";
        case EventCode::StartRefused:
            return "start_refused";
        case EventCode::BrakesReleased:
            return "brakes_released";
        case EventCode::HoldReleased:
            return "hold_released";
        case EventCode::PositionLimit:
            return "position_limit";
        case EventCode::VelocityLimit:
            return "velocity_limit";
        case EventCode::TorqueSaturation:
            return "torque_saturation";
        case EventCode::TrackingError:
            return "tracking_error";
        case EventCode::NonFinite:
            return "non_finite";
        case EventCode::HardwareFault:
            return "hardware_fault";
        case EventCode::Overruns:
            return "overruns";
        case EventCode::CommandWatchdog:
            return "command_watchdog";
        case EventCode::EmergencyStop:
            return "emergency_stop";
        case EventCode::ControlStall:
            return "control_stall";
        case EventCode::ControlGap:
            return "control_gap";
        case EventCode::MissedDeadlines:
            return "missed_deadlines";
        case EventCode::TelemetryDropped:
            return "telemetry_dropped";
        case EventCode::WriteFailed:
            return "write_failed";
    }
    return "unknown";
}

}  // namespace exo
