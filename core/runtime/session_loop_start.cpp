// SessionLoop's start, on the application thread: the drives set up, the start posture
// checked, the approach planned (prepare()), and anchored on the first cycle's reading.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/runtime/session_loop.h"

namespace exo {
namespace {

// How far the measured start posture may be from the exercise's declared one (step start).
constexpr double kStartPostureTolerance = 0.15;  // rad
// How far the arm may move between prepare()'s reading, from which the approach's path was
// checked, and the first cycle's, from which it starts (a few encoder counts are normal).
constexpr double kApproachStartDrift = 0.02;  // rad

}  // namespace

void SessionLoop::checkStartPosture(const HardwareReading& reading) const {
    for (int j = 0; j < kJoints; ++j) {
        const auto& rom = params_.safety.range_of_motion[j];
        if (reading.q[j] < rom.position_min || reading.q[j] > rom.position_max) {
            throw std::runtime_error(fmt::format(
                "start posture: joint {} ({}) is at {:.3f} rad, outside the subject's range "
                "of motion [{:.3f}, {:.3f}] rad",
                j + 1, kJointNames[j], reading.q[j], rom.position_min, rom.position_max));
        }
        // The step start (no approach) needs the arm where the exercise starts.
        if (!params_.approach.enabled &&
            std::fabs(reading.q[j] - start_posture_[j]) > kStartPostureTolerance) {
            throw std::runtime_error(fmt::format(
                "start posture: joint {} ({}) is at {:.3f} rad but the exercise starts at "
                "{:.3f} rad (tolerance {:.2f} rad); move the arm to the start posture",
                j + 1, kJointNames[j], reading.q[j], start_posture_[j], kStartPostureTolerance));
        }
    }
}

void SessionLoop::planApproach(const HardwareReading& reading) {
    if (!params_.approach.enabled) return;
    planned_approach_ = exo::planApproach(reading.q, trajectory_.exerciseStart(), params_.approach,
                                          params_.safety.range_of_motion, params_.period);
    trajectory_.beginWithApproach(planned_approach_);
}

// At the hand-over, t = -(what is left of the enable window + the planned approach): the same
// path from the hand-over's reading, over all that time (no faster than planned).
bool SessionLoop::anchorApproach(const HardwareReading& reading, double t) noexcept {
    const double drift = (reading.q - planned_approach_.from()).cwiseAbs().maxCoeff();
    if (drift > kApproachStartDrift) {
        abort(makeEvent(t, EventCode::PositionLimit, -1, drift, kApproachStartDrift,
                        "approach: the arm moved %.3f rad between the set-up and the first "
                        "cycle (limit %.3f rad); the path checked no longer starts where it is",
                        drift, kApproachStartDrift),
              FaultCode::SafetyTrip);
        return false;
    }
    // From the hand-over's own reading: what a replay starts from.
    trajectory_.beginWithApproach(QuinticMove(reading.q, trajectory_.exerciseStart(), -t));
    return true;
}

void SessionLoop::prepare() {
    setState(SessionState::Preparing, 0.0);
    const auto refuseOnEmergencyStop = [this] {
        if (!commands_.emergencyStopRequested()) return;
        abort(makeEvent(0.0, EventCode::EmergencyStop, -1, 0.0, 0.0,
                        "emergency stop while preparing: the drives were not enabled"),
              FaultCode::EmergencyStop);
        throw std::runtime_error(
            "emergency stop pressed while the session was being prepared: the drives were not "
            "enabled");
    };
    refuseOnEmergencyStop();
    try {
        hardware_.configure();
        HardwareReading reading;
        if (hardware_.read(reading) != HwStatus::Ok) {
            throw std::runtime_error(fmt::format("the hardware reports a fault before start: {}",
                                                 hardware_.fault().message.data()));
        }
        checkStartPosture(reading);
        planApproach(reading);  // refused here, before the drives are enabled
    } catch (const std::exception& e) {
        SessionEvent reason = makeEvent(0.0, EventCode::StartRefused, -1, 0.0, 0.0, "%s", e.what());
        abort(reason, FaultCode::Communication);
        throw std::runtime_error(e.what());
    }
    refuseOnEmergencyStop();  // the last moment before anything is enabled
    try {
        hardware_.activate();
        activated_ = true;
    } catch (const std::exception& e) {
        SessionEvent reason = makeEvent(0.0, EventCode::StartRefused, -1, 0.0, 0.0, "%s", e.what());
        abort(reason, FaultCode::Communication);
        throw std::runtime_error(e.what());
    }
    controller_.reset();
    enable_cycles_ =
        static_cast<std::int64_t>(std::ceil(hardware_.enableTimeLimit() / params_.period - 1e-9));
    approach_cycles_ = enable_cycles_ + std::llround(planned_approach_.duration() / params_.period);
    const double t0 = -static_cast<double>(approach_cycles_) * params_.period;
    if (enable_cycles_ == 0) {
        setState(params_.approach.enabled ? SessionState::Approaching : SessionState::Running, t0);
    }
}

}  // namespace exo
