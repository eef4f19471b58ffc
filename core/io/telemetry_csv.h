#pragma once
// The per-step CSV of a run. Required columns first, in this order:
//   t, q_1, q_2, dq_1, dq_2, q_des_1, q_des_2, u_1, u_2, u_nn_1, u_nn_2, u_sm_1, u_sm_2,
//   s_norm, w_norm, <label>_1 .. <label>_p   (label "theta" for NN-ITSM)
// then: dq_des_1, dq_des_2, e_1, e_2, u_cmd_1, u_cmd_2, u_meas_1, u_meas_2, u_hold_1, u_hold_2,
// tau.
// u_cmd is the command: the controller's u_nn + u_sm and the arm's hold u_hold, which carries the
// arm from the first cycle until the controller has taken it over (core/runtime/arm_hold.h).
// tau is the exercise's own clock beside the session time t (a pause holds it; NaN where it is
// not known: a row from a StepRecord). A stored log's tau is derived when it is read
// (db::TelemetryLogReader, core/metrics/exercise_clock_replay.h): the log does not store it.
// q and dq are the measured values the controller saw, so the file replays exactly;
// u is the torque applied after the limits, u_cmd the command, u_meas what
// the drives measured (their current as joint torque; the simulator: what the plant got),
// all N m. u_nn/u_sm keep the names of seed 000: the controller's model part and its
// robust part (for the seed-001 controllers: the regressor term Y theta_hat and the
// feedback terms).
// Numbers use the shortest text that reads back to the same double.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/csv_file.h"
#include "core/runtime/session_types.h"
#include "core/runtime/step_observer.h"

namespace exo {

class TelemetryCsvWriter final : public StepObserver {
  public:
    // `first_line`, when given, goes before the header (e.g. a "# " line of units).
    TelemetryCsvWriter(const std::string& path, std::string_view parameter_label,
                       int parameter_count, std::string_view first_line = {});
    // The header's column names, in order.
    static std::vector<std::string> columnNames(std::string_view parameter_label,
                                                int parameter_count);
    void onStep(const StepRecord& r) override;
    // The same row from a session's telemetry (`session export --csv`).
    void writeSample(const TelemetrySample& s);
    void close() { file_.close(); }

  private:
    struct Row {
        double t, s_norm, w_norm;
        const Vec2 &q, &dq, &q_des, &dq_des, &u, &u_model, &u_robust, &u_cmd, &u_meas;
        std::span<const double> parameters;
        double tau;
    };
    void writeRow(const Row& r);

    CsvFile file_;
    int parameter_count_;
};

}  // namespace exo
