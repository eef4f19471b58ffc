#pragma once
// A telemetry sample seen as a closed-loop step, so the consumers written for
// `simulate` (TrackingMetrics, TelemetryCsvWriter) serve sessions unchanged.
#include <span>

#include "core/runtime/session_types.h"
#include "core/sim/closed_loop.h"

namespace exo {

inline StepRecord toStepRecord(const TelemetrySample& s) {
    StepRecord r;
    r.index = static_cast<long>(s.cycle);
    r.t = s.t;
    r.measured.q = s.q;
    r.measured.dq = s.dq;
    r.desired.q = s.q_des;
    r.desired.dq = s.dq_des;
    r.control.u = s.u_cmd;
    r.control.u_model = s.u_nn;
    r.control.u_robust = s.u_sm;
    r.control.s_norm = s.s_norm;
    r.control.w_norm = s.w_norm;
    r.u_applied = s.u;
    r.parameters = std::span<const double>(s.parameters.data(), s.parameter_count);
    return r;
}

}  // namespace exo
