#pragma once
// What the impedance fit reads of each logged sample (its cycle, times, state, position and
// measured torque): 64 bytes where a whole TelemetrySample takes about 330, so that the log
// of a 10-minute session is 38 MB in memory during the fit, not 200.
#include <cstdint>
#include <span>
#include <vector>

#include "core/math/types.h"
#include "core/runtime/session_types.h"

namespace exo::services {

struct MotionSample {
    std::uint64_t cycle = 0;
    double t = 0.0;
    // The exercise's clock: what an assessment's segments are timed by (a stored log's is
    // derived as it is read, db::TelemetryLogReader; NaN: not known, then t stands in for it).
    double tau = 0.0;
    Vec2 q = Vec2::Zero();
    Vec2 u_meas = Vec2::Zero();
    SessionState state = SessionState::Idle;
};

using MotionLog = std::vector<MotionSample>;

MotionSample motionOf(const TelemetrySample& s) noexcept;
// Appends the samples' motion to `log` (a caller reading chunks reserves the total first).
void appendMotion(std::span<const TelemetrySample> samples, MotionLog& log);
MotionLog motionLog(std::span<const TelemetrySample> samples);

}  // namespace exo::services
