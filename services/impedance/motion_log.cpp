#include "services/impedance/motion_log.h"

namespace exo::services {

MotionSample motionOf(const TelemetrySample& s) noexcept {
    MotionSample m;
    m.cycle = s.cycle;
    m.t = s.t;
    m.tau = s.exercise_time;
    m.q = s.q;
    m.u_meas = s.u_meas;
    m.state = s.state;
    return m;
}

void appendMotion(std::span<const TelemetrySample> samples, MotionLog& log) {
    for (const TelemetrySample& s : samples) log.push_back(motionOf(s));
}

MotionLog motionLog(std::span<const TelemetrySample> samples) {
    MotionLog log;
    log.reserve(samples.size());
    appendMotion(samples, log);
    return log;
}

}  // namespace exo::services
