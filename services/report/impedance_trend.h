#pragma once
// A subject's joint impedance over their sessions, as the Subjects page and the progress
// report draw it: per joint the stiffness, damping and reflex gain of every fitted session
// (assessments and ordinary sessions, oldest first) with their 95 % intervals, and per
// figure the minimal detectable change from the days with repeated assessments
// (minimal_detectable_change.h), drawn as a band around the first assessment day's mean.
// Only assessments give the MDC and the baseline: ordinary sessions fit one speed band and
// have wider intervals. Read from the database; no painting.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/database.h"
#include "db/impedance_repository.h"
#include "services/report/minimal_detectable_change.h"

namespace exo::report {

// RangeOfMotion: an assessment's passive range at the end-feel torque (rad; no interval), for
// every assessment that measured it, fitted or not.
enum class ImpedanceQuantity { Stiffness, Damping, ReflexGain, RangeOfMotion };
inline constexpr int kTrendQuantities = 4;
inline constexpr std::array<ImpedanceQuantity, kTrendQuantities> kTrendQuantityList = {
    ImpedanceQuantity::Stiffness, ImpedanceQuantity::Damping, ImpedanceQuantity::ReflexGain,
    ImpedanceQuantity::RangeOfMotion};

// A session with a stored fit, at x = its index in ImpedanceTrend::sessions.
struct TrendSession {
    std::int64_t session_id = 0;
    std::string started_at;  // UTC
    std::string day;         // UTC date (YYYY-MM-DD): what "the same day" means for the MDC
    bool from_assessment = false;
};

struct TrendPoint {
    int session = 0;          // index into ImpedanceTrend::sessions
    db::StoredFigure figure;  // SI units
    bool from_assessment = false;
};

struct QuantityTrend {
    ImpedanceQuantity quantity = ImpedanceQuantity::Stiffness;
    std::vector<TrendPoint> points;              // the fitted sessions only
    std::optional<MinimalDetectableChange> mdc;  // none until a day has two assessments
    // The mean of the first assessment day's values: the band is baseline ± MDC.
    std::optional<double> baseline;
};

struct JointTrend {
    std::array<QuantityTrend, kTrendQuantities> quantities{};
    int not_fitted = 0;  // sessions whose fit of this joint failed
    // The newest such session's joint: its reason (code and figures) and English text.
    std::optional<db::StoredJointImpedance> last_not_fitted;
    const QuantityTrend& of(ImpedanceQuantity q) const {
        return quantities[static_cast<std::size_t>(q)];
    }
};

struct ImpedanceTrend {
    std::vector<TrendSession> sessions;  // oldest first
    std::array<JointTrend, kJoints> joints{};
    int assessments = 0;  // among sessions

    bool empty() const { return sessions.empty(); }
};

// The joint's figure (RangeOfMotion: its range, an interval of zero width; none when the
// joint has no measured range or, for the others, was not fitted).
std::optional<db::StoredFigure> figureOf(const db::StoredJointImpedance& joint,
                                         ImpedanceQuantity q);
// A figure whose 95 % interval is wider than the figure itself says little: shown greyed,
// "not reliable" (the card, the trends, the PDF). Not for an angle (the rest angle q0), whose
// size is where it points, not how much there is.
bool notReliable(const db::StoredFigure& f);

// From a subject's stored fits in time order (db::ImpedanceRepository::listForSubject).
ImpedanceTrend impedanceTrend(const std::vector<db::ImpedanceHistoryEntry>& history);
ImpedanceTrend loadImpedanceTrend(db::Database& database, std::int64_t subject_id);

}  // namespace exo::report
