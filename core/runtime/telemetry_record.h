#pragma once
// A telemetry sample seen as one step by its consumers (TrackingMetrics,
// TelemetryCsvWriter, ParameterDrift, the CAN log).
#include <span>

#include "core/runtime/session_types.h"
#include "core/runtime/step_observer.h"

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
    r.control.u_model = s.u_model;
    r.control.u_robust = s.u_robust;
    r.control.s_norm = s.s_norm;
    r.control.w_norm = s.w_norm;
    r.u_applied = s.u;
    r.u_measured = s.u_meas;
    r.parameters = std::span<const double>(s.parameters.data(), s.parameter_count);
    return r;
}

}  // namespace exo
