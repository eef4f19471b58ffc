#include "services/impedance/range_at_torque.h"

#include <algorithm>
#include <cmath>

namespace exo::services {
namespace {

struct Extreme {
    double angle = 0.0;
    double torque = 0.0;
};

// Where a slow stretch stopped (its furthest measured angle in its direction) and the
// tissue's resistance there (at rest: the arm's gravity and the measured torque alone).
std::optional<Extreme> extremeOf(const MotionLog& log, const AssessmentSegment& s,
                                 const EndFeelSettings& settings) {
    const double direction = s.velocity < 0.0 ? -1.0 : 1.0;
    const auto first =
        std::lower_bound(log.begin(), log.end(), s.start,
                         [](const MotionSample& m, double t) { return segmentTime(m) < t; });
    std::optional<Extreme> best;
    for (auto it = first; it != log.end() && segmentTime(*it) <= s.end; ++it) {
        if (it->state != SessionState::Running) continue;
        const double q = it->q[s.joint];
        if (best && direction * (q - best->angle) <= 0.0) continue;
        const Vec2 resistance =
            EndFeelWatch::resistance(settings.rigid, it->q, Vec2::Zero(), Vec2::Zero(), it->u_meas);
        best = Extreme{q, direction * resistance[s.joint]};
    }
    return best;
}

// The ends' "why": the patient's when any stretch toward that end stopped before the plan.
StretchEnd endedBy(StretchEnd a, StretchEnd b) {
    if (a == StretchEnd::DriveLimit || b == StretchEnd::DriveLimit) return StretchEnd::DriveLimit;
    if (a == StretchEnd::EndFeel || b == StretchEnd::EndFeel) return StretchEnd::EndFeel;
    return StretchEnd::Plan;
}

}  // namespace

double segmentTime(const MotionSample& s) noexcept { return std::isfinite(s.tau) ? s.tau : s.t; }

std::optional<RangeAtTorque> rangeAtTorque(const MotionLog& log,
                                           const std::vector<AssessmentSegment>& segments,
                                           const EndFeelSettings& settings, int joint) {
    RangeAtTorque r;
    r.end_feel_torque = settings.torque[joint];
    int counts[2] = {0, 0};  // low, high
    double sums[2] = {0.0, 0.0}, torques[2] = {0.0, 0.0};
    StretchEnd why[2] = {StretchEnd::Plan, StretchEnd::Plan};
    for (const AssessmentSegment& s : segments) {
        if (s.joint != joint || s.band != AssessmentBand::Slow) continue;
        const auto e = extremeOf(log, s, settings);
        if (!e) continue;
        const int end = s.velocity < 0.0 ? 0 : 1;
        ++counts[end];
        sums[end] += e->angle;
        torques[end] += e->torque;
        why[end] = endedBy(why[end], s.ended_by);
    }
    if (counts[0] == 0 || counts[1] == 0) return std::nullopt;
    r.low = {sums[0] / counts[0], why[0], torques[0] / counts[0]};
    r.high = {sums[1] / counts[1], why[1], torques[1] / counts[1]};
    return r;
}

}  // namespace exo::services
