#pragma once
// One pass over a stored session's 1 kHz log: the series its plots draw (SessionSeries)
// and the figures the report needs that the stored metrics do not hold: the range of
// motion reached, the RMS and peak torque, and when the adaptation was active (||s|| >=
// delta) or frozen. Figures are over the exercise itself (core/metrics/exercise_phase.h:
// no approach, no pause), like the stored metrics; a log with no exercise sample (cut short)
// is taken whole.
#include <array>
#include <cstdint>
#include <span>

#include "core/runtime/session_types.h"
#include "db/connection.h"
#include "services/report/session_series.h"

namespace exo::report {

struct JointLogFigures {
    double q_min = 0.0;  // rad, measured
    double q_max = 0.0;
    double rms_u = 0.0;       // N m, applied
    double peak_abs_u = 0.0;  // N m
    double rms_e = 0.0;       // rad, q_des - q
    double max_abs_e = 0.0;   // rad
};

struct SessionLogFigures {
    std::int64_t samples = 0;           // in the log
    std::int64_t exercise_samples = 0;  // those the figures are over
    double t_first = 0.0;
    double t_last = 0.0;
    std::array<JointLogFigures, kJoints> joint{};
    // Adaptation (NN-ITSM: no update while ||s|| < delta).
    double adaptation_active_s = 0.0;  // time with ||s|| >= delta
    double frozen_from_s = -1.0;       // after the last ||s|| >= delta; < 0: never above
    bool any_above_delta = false;
    double last_above_s = -1.0;  // the last time ||s|| >= delta; < 0: never
    double peak_s_norm = 0.0;
    double final_w_norm = 0.0;
};

struct SessionLogDigest {
    SessionSeries series;
    SessionLogFigures figures;
};

class SessionLogDigester {
  public:
    explicit SessionLogDigester(double delta) : delta_(delta) {}
    void add(std::span<const TelemetrySample> samples);
    SessionLogDigest finish(std::int64_t session_id);

  private:
    struct Sums {
        std::array<double, 2> u{};
        std::array<double, 2> e{};
    };
    void addToFigures(const TelemetrySample& s, SessionLogFigures& f, Sums& sq, double& last_t,
                      bool& first);

    double delta_;
    SessionSeriesDecimator decimator_;
    // Two sets: over the running samples, and over all (used when none was running).
    SessionLogFigures running_, all_;
    Sums sq_running_{}, sq_all_{};
    double last_running_ = 0.0, last_all_ = 0.0;
    bool first_running_ = true, first_all_ = true;
};

// Reads session `session_id`'s log over `connection`. Throws db::DbError for a bad chunk.
SessionLogDigest digestSessionLog(db::Connection& connection, std::int64_t session_id,
                                  double delta);

}  // namespace exo::report
