#include "services/impedance/impedance_samples.h"

#include <cmath>

#include "core/estimate/smooth_derivative.h"
#include "services/impedance/range_at_torque.h"

namespace exo::services {
namespace {

double logPeriod(const MotionLog& log) {
    for (std::size_t i = 1; i < log.size(); ++i) {
        if (log[i].cycle == log[i - 1].cycle + 1 && log[i].t > log[i - 1].t) {
            return log[i].t - log[i - 1].t;
        }
    }
    return 0.001;
}

// One contiguous stretch of running samples [first, last).
void addRun(const MotionLog& log, std::size_t first, std::size_t last, const ArmDynamics& exo,
            const SmoothDerivative& kernel, int decimation, double dt, ArmSamples& out) {
    const std::size_t n = last - first;
    const std::size_t m = static_cast<std::size_t>(kernel.halfWindow());
    if (n < 2 * m + 2) return;
    std::vector<double> q[kJoints], u[kJoints], nonlinear[kJoints];
    std::vector<double> sin1(n), sin12(n);
    const std::size_t base = out.velocity[0].size();
    for (int j = 0; j < kJoints; ++j) {
        q[j].resize(n);
        u[j].resize(n);
        nonlinear[j].resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const MotionSample& s = log[first + i];
            q[j][i] = s.q[j];
            // The drives measure the torque that acted over the period ending at t_k (the
            // simulator and the emulator alike): with the next one, centred on t_k.
            const MotionSample& after = log[first + (i + 1 < n ? i + 1 : i)];
            u[j][i] = 0.5 * (s.u_meas[j] + after.u_meas[j]);
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t a = i > 0 ? i - 1 : i, b = i + 1 < n ? i + 1 : i;
            out.velocity[j].push_back((q[j][b] - q[j][a]) / (static_cast<double>(b - a) * dt));
        }
    }
    // The exoskeleton's gravity and friction, and the arm's gravity columns, at the full rate.
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 qi(q[0][i], q[1][i]);
        const Vec2 vi(out.velocity[0][base + i], out.velocity[1][base + i]);
        const Vec2 pd = exo.potentialTorque(qi) + exo.dissipation(vi);
        for (int j = 0; j < kJoints; ++j) nonlinear[j][i] = pd[j];
        sin1[i] = std::sin(qi[0]);
        sin12[i] = std::sin(qi[0] + qi[1]);
    }
    const std::size_t step = static_cast<std::size_t>(decimation);
    for (std::size_t i = m; i + m + 1 < n; i += step) {  // u[i + m] is a real pair
        ArmSample a;
        a.t = segmentTime(log[first + i]);  // the exercise's clock: what segments are timed by
        a.centre = base + i;
        Vec2 measured, smoothed_nonlinear;
        for (int j = 0; j < kJoints; ++j) {
            a.q[j] = kernel.at(q[j], i, 0);
            a.dq[j] = kernel.at(q[j], i, 1);
            a.ddq[j] = kernel.at(q[j], i, 2);
            measured[j] = kernel.at(u[j], i, 0);
            smoothed_nonlinear[j] = kernel.at(nonlinear[j], i, 0);
        }
        a.sin1 = kernel.at(sin1, i, 0);
        a.sin12 = kernel.at(sin12, i, 0);
        const Vec2 model =
            exo.inertia(a.q) * a.ddq + exo.coriolis(a.q, a.dq) * a.dq + smoothed_nonlinear;
        a.tau = measured - model;
        if (a.q.allFinite() && a.dq.allFinite() && a.tau.allFinite()) out.samples.push_back(a);
    }
}

}  // namespace

ArmSamples armSamples(const MotionLog& log, const ArmDynamics& exo, int half_window,
                      int decimation) {
    const double period = logPeriod(log);
    const SmoothDerivative kernel(half_window, period);
    ArmSamples out;
    out.period = period * decimation;
    out.weights = kernel.weights(0);
    std::size_t first = 0;
    while (first < log.size()) {
        if (log[first].state != SessionState::Running) {
            ++first;
            continue;
        }
        std::size_t last = first + 1;
        while (last < log.size() && log[last].state == SessionState::Running &&
               log[last].cycle == log[last - 1].cycle + 1) {
            ++last;
        }
        addRun(log, first, last, exo, kernel, decimation, period, out);
        first = last;
    }
    return out;
}

}  // namespace exo::services
