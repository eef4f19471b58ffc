#include "services/estimate/impedance_samples.h"

#include <cmath>

#include "core/estimate/savitzky_golay.h"

namespace exo::services {
namespace {

double logPeriod(const std::vector<TelemetrySample>& log) {
    for (std::size_t i = 1; i < log.size(); ++i) {
        if (log[i].cycle == log[i - 1].cycle + 1 && log[i].t > log[i - 1].t) {
            return log[i].t - log[i - 1].t;
        }
    }
    return 0.001;
}

// One contiguous stretch of running samples [first, last).
void addRun(const std::vector<TelemetrySample>& log, std::size_t first, std::size_t last,
            const ArmDynamics& exo, const SavitzkyGolay& sg, int decimation, ArmSamples& out) {
    const std::size_t n = last - first;
    const std::size_t m = static_cast<std::size_t>(sg.halfWindow());
    if (n < 2 * m + 2) return;
    std::vector<double> q[kJoints], u[kJoints];
    for (int j = 0; j < kJoints; ++j) {
        q[j].resize(n);
        u[j].resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const TelemetrySample& s = log[first + i];
            q[j][i] = s.q[j];
            // The torque of cycle k acts over [t_k, t_k+1): with the one before, centred on t_k.
            const TelemetrySample& before = log[first + (i > 0 ? i - 1 : 0)];
            u[j][i] = 0.5 * (before.u_meas[j] + s.u_meas[j]);
        }
    }
    const std::size_t step = static_cast<std::size_t>(decimation);
    for (std::size_t i = m + 1; i + m < n; i += step) {  // i > m: u[i - window] is a real pair
        ArmSample a;
        a.t = log[first + i].t;
        Vec2 measured;
        for (int j = 0; j < kJoints; ++j) {
            a.q[j] = sg.at(q[j], i, 0);
            a.dq[j] = sg.at(q[j], i, 1);
            a.ddq[j] = sg.at(q[j], i, 2);
            measured[j] = sg.at(u[j], i, 0);
        }
        const Vec2 model = exo.inertia(a.q) * a.ddq + exo.coriolis(a.q, a.dq) * a.dq +
                           exo.potentialTorque(a.q) + exo.dissipation(a.dq);
        a.tau = measured - model;
        if (a.q.allFinite() && a.dq.allFinite() && a.tau.allFinite()) out.samples.push_back(a);
    }
}

}  // namespace

ArmSamples armSamples(const std::vector<TelemetrySample>& log, const ArmDynamics& exo,
                      int half_window, int decimation) {
    const double period = logPeriod(log);
    const SavitzkyGolay sg(half_window, period);
    ArmSamples out;
    out.period = period * decimation;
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
        addRun(log, first, last, exo, sg, decimation, out);
        first = last;
    }
    return out;
}

}  // namespace exo::services
