#include "services/report/session_log_digest.h"

#include <algorithm>
#include <cmath>

#include "core/metrics/exercise_phase.h"
#include "db/telemetry_log.h"

namespace exo::report {

void SessionLogDigester::addToFigures(const TelemetrySample& s, SessionLogFigures& f, Sums& sq,
                                      double& last_t, bool& first) {
    const double dt = first ? 0.0 : std::max(0.0, s.t - last_t);
    if (first) f.t_first = s.t;
    f.t_last = s.t;
    ++f.exercise_samples;
    for (int j = 0; j < kJoints; ++j) {
        JointLogFigures& jf = f.joint[static_cast<std::size_t>(j)];
        const double q = s.q[j];
        const double u = s.u[j];
        if (first) jf.q_min = jf.q_max = q;
        jf.q_min = std::min(jf.q_min, q);
        jf.q_max = std::max(jf.q_max, q);
        jf.peak_abs_u = std::max(jf.peak_abs_u, std::fabs(u));
        const double e = s.q_des[j] - q;
        jf.max_abs_e = std::max(jf.max_abs_e, std::fabs(e));
        sq.u[static_cast<std::size_t>(j)] += u * u;
        sq.e[static_cast<std::size_t>(j)] += e * e;
    }
    f.peak_s_norm = std::max(f.peak_s_norm, s.s_norm);
    f.final_w_norm = s.w_norm;
    if (s.s_norm >= delta_) {
        f.last_above_s = s.t;
        f.adaptation_active_s += dt;
        f.any_above_delta = true;
        f.frozen_from_s = -1.0;
    } else if (f.any_above_delta && f.frozen_from_s < 0.0) {
        f.frozen_from_s = s.t;
    }
    last_t = s.t;
    first = false;
}

void SessionLogDigester::add(std::span<const TelemetrySample> samples) {
    decimator_.add(samples);
    for (const TelemetrySample& s : samples) {
        if (!std::isfinite(s.t)) continue;
        ++all_.samples;
        addToFigures(s, all_, sq_all_, last_all_, first_all_);
        if (isExerciseSample(s)) {
            addToFigures(s, running_, sq_running_, last_running_, first_running_);
        }
    }
}

SessionLogDigest SessionLogDigester::finish(std::int64_t session_id) {
    SessionLogDigest out;
    out.series = decimator_.finish(session_id);
    const bool use_running = running_.exercise_samples > 0;
    out.figures = use_running ? running_ : all_;
    const auto& sq = use_running ? sq_running_ : sq_all_;
    out.figures.samples = all_.samples;
    const auto n = static_cast<double>(std::max<std::int64_t>(1, out.figures.exercise_samples));
    for (std::size_t j = 0; j < sq.u.size(); ++j) {
        out.figures.joint[j].rms_u = std::sqrt(sq.u[j] / n);
        out.figures.joint[j].rms_e = std::sqrt(sq.e[j] / n);
    }
    return out;
}

SessionLogDigest digestSessionLog(db::Connection& connection, std::int64_t session_id,
                                  double delta) {
    SessionLogDigester digester(delta);
    db::TelemetryLogReader(connection)
        .forEachChunk(session_id, [&](std::span<const TelemetrySample> s) { digester.add(s); });
    return digester.finish(session_id);
}

}  // namespace exo::report
