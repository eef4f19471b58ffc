#include "services/report/impedance_trend.h"

#include <cmath>
#include <map>

namespace exo::report {

std::optional<db::StoredFigure> figureOf(const db::StoredJointImpedance& joint,
                                         ImpedanceQuantity q) {
    if (q == ImpedanceQuantity::RangeOfMotion) {
        if (!joint.range) return std::nullopt;
        const double r = joint.range->range();
        return db::StoredFigure{r, r, r};
    }
    if (!joint.fitted) return std::nullopt;
    switch (q) {
        case ImpedanceQuantity::Stiffness:
            return joint.stiffness;
        case ImpedanceQuantity::Damping:
            return joint.damping;
        case ImpedanceQuantity::ReflexGain:
            return joint.reflex_gain;
        case ImpedanceQuantity::RangeOfMotion:
            break;
    }
    return std::nullopt;
}

bool notReliable(const db::StoredFigure& f) { return f.ci_high - f.ci_low > std::abs(f.value); }

namespace {

void addMdcAndBaseline(const ImpedanceTrend& trend, QuantityTrend& q) {
    std::map<std::string, std::vector<double>> by_day;  // ordered: the first day first
    for (const TrendPoint& p : q.points) {
        if (!p.from_assessment) continue;
        by_day[trend.sessions[static_cast<std::size_t>(p.session)].day].push_back(p.figure.value);
    }
    if (by_day.empty()) return;
    const std::vector<double>& first = by_day.begin()->second;
    double sum = 0.0;
    for (double v : first) sum += v;
    q.baseline = sum / static_cast<double>(first.size());
    std::vector<std::vector<double>> days;
    for (auto& [day, values] : by_day) days.push_back(std::move(values));
    q.mdc = minimalDetectableChange(days);
}

}  // namespace

ImpedanceTrend impedanceTrend(const std::vector<db::ImpedanceHistoryEntry>& history) {
    ImpedanceTrend trend;
    for (const db::ImpedanceHistoryEntry& e : history) {
        const int index = static_cast<int>(trend.sessions.size());
        const bool assessment = e.impedance.from_assessment;
        trend.sessions.push_back(
            {e.session_id, e.started_at, e.started_at.substr(0, 10), assessment});
        if (assessment) ++trend.assessments;
        for (int j = 0; j < kJoints; ++j) {
            const db::StoredJointImpedance& joint = e.impedance.joints[static_cast<std::size_t>(j)];
            JointTrend& jt = trend.joints[static_cast<std::size_t>(j)];
            if (!joint.fitted) {
                ++jt.not_fitted;
                jt.last_not_fitted = joint;
            }
            for (ImpedanceQuantity q : kTrendQuantityList) {
                const auto figure = figureOf(joint, q);
                if (!figure) continue;
                QuantityTrend& qt = jt.quantities[static_cast<std::size_t>(q)];
                qt.points.push_back({index, *figure, assessment});
            }
        }
    }
    for (JointTrend& jt : trend.joints) {
        for (ImpedanceQuantity q : kTrendQuantityList) {
            QuantityTrend& qt = jt.quantities[static_cast<std::size_t>(q)];
            qt.quantity = q;
            addMdcAndBaseline(trend, qt);
        }
    }
    return trend;
}

ImpedanceTrend loadImpedanceTrend(db::Database& database, std::int64_t subject_id) {
    return impedanceTrend(
        db::ImpedanceRepository(database.connection()).listForSubject(subject_id));
}

}  // namespace exo::report
