#include "core/io/telemetry_csv.h"

#include <iterator>
#include <limits>

#include <fmt/ranges.h>

namespace exo {

std::vector<std::string> TelemetryCsvWriter::columnNames(std::string_view parameter_label,
                                                         int parameter_count) {
    std::vector<std::string> names{"t",       "q_1",     "q_2",    "dq_1",   "dq_2",
                                   "q_des_1", "q_des_2", "u_1",    "u_2",    "u_nn_1",
                                   "u_nn_2",  "u_sm_1",  "u_sm_2", "s_norm", "w_norm"};
    for (int i = 1; i <= parameter_count; ++i) {
        names.push_back(fmt::format("{}_{}", parameter_label, i));
    }
    for (const char* n : {"dq_des_1", "dq_des_2", "e_1", "e_2", "u_cmd_1", "u_cmd_2", "u_meas_1",
                          "u_meas_2", "u_hold_1", "u_hold_2", "tau"}) {
        names.emplace_back(n);
    }
    return names;
}

TelemetryCsvWriter::TelemetryCsvWriter(const std::string& path, std::string_view parameter_label,
                                       int parameter_count, std::string_view first_line)
    : file_(path), parameter_count_(parameter_count) {
    auto out = std::back_inserter(file_.buffer());
    if (!first_line.empty()) fmt::format_to(out, "{}\n", first_line);
    fmt::format_to(out, "{}\n", fmt::join(columnNames(parameter_label, parameter_count), ","));
}

void TelemetryCsvWriter::onStep(const StepRecord& r) {
    const auto& m = r.measured;
    const auto& d = r.desired;
    const auto& c = r.control;
    // A step record carries no exercise clock: tau not known.
    writeRow({r.t, c.s_norm, c.w_norm, m.q, m.dq, d.q, d.dq, r.u_applied, c.u_model, c.u_robust,
              c.u, r.u_measured, r.parameters, std::numeric_limits<double>::quiet_NaN()});
}

void TelemetryCsvWriter::writeSample(const TelemetrySample& s) {
    writeRow({s.t, s.s_norm, s.w_norm, s.q, s.dq, s.q_des, s.dq_des, s.u, s.u_model, s.u_robust,
              s.u_cmd, s.u_meas, std::span<const double>(s.parameters.data(), s.parameter_count),
              s.exercise_time});
}

void TelemetryCsvWriter::writeRow(const Row& r) {
    auto out = std::back_inserter(file_.buffer());
    fmt::format_to(out, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", r.t, r.q[0], r.q[1],
                   r.dq[0], r.dq[1], r.q_des[0], r.q_des[1], r.u[0], r.u[1], r.u_model[0],
                   r.u_model[1], r.u_robust[0], r.u_robust[1], r.s_norm, r.w_norm);
    for (int i = 0; i < parameter_count_; ++i) {
        const double value = i < static_cast<int>(r.parameters.size()) ? r.parameters[i] : 0.0;
        fmt::format_to(out, ",{}", value);
    }
    const Vec2 e = r.q_des - r.q;
    // The arm's hold: what the command adds to the controller's own torque.
    const Vec2 hold = r.u_cmd - (r.u_model + r.u_robust);
    fmt::format_to(out, ",{},{},{},{},{},{},{},{},{},{},{}\n", r.dq_des[0], r.dq_des[1], e[0], e[1],
                   r.u_cmd[0], r.u_cmd[1], r.u_meas[0], r.u_meas[1], hold[0], hold[1], r.tau);
    file_.rowDone();
}

}  // namespace exo
