#pragma once
// The patient's joint impedance fitted from a session's log (issue 21), as stored: per joint
// the five figures of tau_h = -K (q - q0) - B dq - R max(0, |dq| - v_th) sign(dq) with their
// 95 % intervals, the fit's R², the catch angle, or why the joint could not be fitted. The
// estimator (services/estimate) computes it; this layer only keeps it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/exercise/end_feel_watch.h"
#include "core/math/types.h"
#include "db/connection.h"
#include "db/impedance_reason.h"
#include "db/session_repository.h"

namespace exo::db {

// A figure and its 95 % confidence interval, SI units.
struct StoredFigure {
    double value = 0.0;
    double ci_low = 0.0;
    double ci_high = 0.0;
};

// One end of the range an assessment reached (schema 12).
struct StoredRangeEnd {
    double angle = 0.0;  // rad, measured (the mean over the slow stretches toward it)
    StretchEnd ended_by = StretchEnd::Plan;
    double torque = 0.0;  // N m, the tissue's resistance there
};

// The joint's passive range of motion at its end-feel torque.
struct StoredRange {
    StoredRangeEnd low, high;
    double end_feel_torque = 0.0;  // N m
    double range() const noexcept { return high.angle - low.angle; }
};

struct StoredJointImpedance {
    bool fitted = false;
    // Why not, when not fitted: the code with its figures (the GUI words it), and its English
    // text (the CLI prints it; a row older than schema 9 has only the text: code TextOnly).
    NotFittedReason reason;
    std::string why_not;                // empty when fitted
    StoredFigure stiffness;             // K, N m/rad
    StoredFigure damping;               // B, N m s/rad
    StoredFigure rest_angle;            // q0, rad
    StoredFigure reflex_gain;           // R, N m s/rad
    StoredFigure reflex_threshold;      // v_th, rad/s
    double r2 = 0.0;                    // of the fit
    std::optional<double> catch_angle;  // rad; none when no catch was found
    std::int64_t samples = 0;           // used by the fit
    bool single_speed_band = false;     // one speed band only (a sinusoid): wider intervals
    std::optional<StoredRange> range;   // an assessment's, fitted or not (schema 12)
};

struct StoredImpedance {
    std::int64_t session_id = 0;
    bool from_assessment = false;  // the passive stretch protocol, not an ordinary session
    int estimator_version = 1;
    std::string computed_at;  // UTC, set by the database
    std::array<StoredJointImpedance, kJoints> joints{};
};

// One fit in a subject's history, with the session it came from.
struct ImpedanceHistoryEntry {
    std::int64_t session_id = 0;
    std::string started_at;  // the session's, UTC
    SessionKind kind = SessionKind::Exercise;
    SessionStatus status = SessionStatus::Completed;
    StoredImpedance impedance;
};

class ImpedanceRepository {
  public:
    explicit ImpedanceRepository(Connection& connection) : c_(connection) {}

    // Stores the fit of `impedance.session_id`, replacing an earlier fit of it. Throws
    // ValidationError for an unknown session, a joint fitted with a non-finite figure or
    // with a reason, or not fitted without a reason code and its text.
    void save(const StoredImpedance& impedance);
    std::optional<StoredImpedance> find(std::int64_t session_id) const;
    // A subject's fits in the time order of their sessions (oldest first).
    std::vector<ImpedanceHistoryEntry> listForSubject(std::int64_t subject_id) const;

  private:
    Connection& c_;
};

}  // namespace exo::db
