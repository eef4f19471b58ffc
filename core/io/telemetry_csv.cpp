#include "core/io/telemetry_csv.h"

#include <iterator>

namespace exo {

TelemetryCsvWriter::TelemetryCsvWriter(const std::string& path, std::string_view parameter_label,
                                       int parameter_count)
    : file_(path), parameter_count_(parameter_count) {
    auto out = std::back_inserter(file_.buffer());
    fmt::format_to(out,
                   "t,q_1,q_2,dq_1,dq_2,q_des_1,q_des_2,u_1,u_2,u_nn_1,u_nn_2,u_sm_1,u_sm_2,"
                   "s_norm,w_norm");
    for (int i = 1; i <= parameter_count; ++i) fmt::format_to(out, ",{}_{}", parameter_label, i);
    fmt::format_to(out, ",dq_des_1,dq_des_2,e_1,e_2,u_cmd_1,u_cmd_2\n");
}

void TelemetryCsvWriter::onStep(const StepRecord& r) {
    auto out = std::back_inserter(file_.buffer());
    const auto& m = r.measured;
    const auto& d = r.desired;
    const auto& c = r.control;
    fmt::format_to(out, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", r.t, m.q[0], m.q[1],
                   m.dq[0], m.dq[1], d.q[0], d.q[1], r.u_applied[0], r.u_applied[1],
                   c.u_model[0], c.u_model[1], c.u_robust[0], c.u_robust[1], c.s_norm,
                   c.w_norm);
    for (int i = 0; i < parameter_count_; ++i) {
        const double value = i < static_cast<int>(r.parameters.size()) ? r.parameters[i] : 0.0;
        fmt::format_to(out, ",{}", value);
    }
    const Vec2 e = d.q - m.q;
    fmt::format_to(out, ",{},{},{},{},{},{}\n", d.dq[0], d.dq[1], e[0], e[1], c.u[0], c.u[1]);
    file_.rowDone();
}

}  // namespace exo
