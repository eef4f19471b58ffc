#include "ui/report/impedance_text.h"

#include <cmath>

#include <QLocale>

#include "ui/report/report_format.h"

namespace exo::ui {

namespace {

constexpr double kRadiansPerDegree = 1.0 / report_format::kDegreesPerRadian;

struct Row {
    QString name;
    const db::StoredFigure* figure;
    QString si_unit;
    QString clinical_unit;
    double clinical_scale;  // clinical = SI * scale
    int si_decimals;
    int clinical_decimals;
};

// `magnitude`: a figure of how much (a stiffness, a gain), which an interval wider than itself
// makes unreliable; an angle is where, not how much.
QString interval(const db::StoredFigure& f, double scale, int decimals, const QString& unit,
                 bool magnitude) {
    // Zero width: the data had no noise (a noiseless simulation), not an exact patient.
    if (f.ci_high - f.ci_low <= 1e-12 * std::max(1.0, std::abs(f.value)))
        return ImpedanceText::tr("%1 %2 (no interval: noiseless data)")
            .arg(ImpedanceText::number(f.value * scale, decimals), unit);
    const QString low = ImpedanceText::number(f.ci_low * scale, decimals);
    const QString high = ImpedanceText::number(f.ci_high * scale, decimals);
    // Narrower than the digits shown: "[0.000, 0.000]" would read as no interval at all.
    const double digits = std::pow(10.0, decimals);
    const bool same =
        std::round(f.ci_low * scale * digits) == std::round(f.ci_high * scale * digits);
    const QString text =
        same ? ImpedanceText::tr("%1 %2 (interval narrower than the digits shown)")
                   .arg(ImpedanceText::number(f.value * scale, decimals), unit)
             : ImpedanceText::tr("%1 [%2, %3] %4")
                   .arg(ImpedanceText::number(f.value * scale, decimals), low, high, unit);
    if (magnitude && report::notReliable(f))
        return ImpedanceText::tr("%1, not reliable", "an interval wider than the figure").arg(text);
    return text;
}

QString endWords(StretchEnd why) {
    switch (why) {
        case StretchEnd::Plan:
            return ImpedanceText::tr("edge of the allowed range");
        case StretchEnd::EndFeel:
            return ImpedanceText::tr("end-feel");
        case StretchEnd::DriveLimit:
            return ImpedanceText::tr("drive near its limit");
    }
    return {};
}

// "the shoulder": the joint inside a sentence.
QString jointInSentence(int joint) {
    return joint == 0 ? ImpedanceText::tr("the shoulder") : ImpedanceText::tr("the elbow");
}

// A limit as given (0.05, 10): no trailing zeros.
QString limit(double value) { return QLocale().toString(value, 'g', 6); }

}  // namespace

QString ImpedanceText::jointName(int joint) { return joint == 0 ? tr("Shoulder") : tr("Elbow"); }

QString ImpedanceText::figureTitle(int joint, report::ImpedanceQuantity quantity) {
    switch (quantity) {
        case report::ImpedanceQuantity::RangeOfMotion:
            return tr("%1 range at end-feel").arg(jointName(joint));
        case report::ImpedanceQuantity::Stiffness:
            return tr("%1 stiffness K").arg(jointName(joint));
        case report::ImpedanceQuantity::Damping:
            return tr("%1 damping B").arg(jointName(joint));
        case report::ImpedanceQuantity::ReflexGain:
            return tr("%1 reflex gain R").arg(jointName(joint));
    }
    return {};
}

QString ImpedanceText::symbol(report::ImpedanceQuantity quantity) {
    switch (quantity) {
        case report::ImpedanceQuantity::RangeOfMotion:
            return tr("ROM", "passive range of motion");
        case report::ImpedanceQuantity::Stiffness:
            return QStringLiteral("K");
        case report::ImpedanceQuantity::Damping:
            return QStringLiteral("B");
        case report::ImpedanceQuantity::ReflexGain:
            return QStringLiteral("R");
    }
    return {};
}

QString ImpedanceText::siUnit(report::ImpedanceQuantity quantity) {
    if (quantity == report::ImpedanceQuantity::RangeOfMotion) return tr("°");
    return quantity == report::ImpedanceQuantity::Stiffness ? tr("N·m/rad") : tr("N·m·s/rad");
}

QString ImpedanceText::number(double value, int decimals) {
    return report_format::fixed(value, decimals);
}

std::vector<QStringList> ImpedanceText::figureRows(const db::StoredJointImpedance& j) {
    // A damping or reflex gain per °/s is the same number of N·m·s per degree.
    const Row rows[] = {
        {tr("Stiffness K"), &j.stiffness, tr("N·m/rad"), tr("N·m/°"), kRadiansPerDegree, 2, 3},
        {tr("Damping B"), &j.damping, tr("N·m·s/rad"), tr("N·m·s/°"), kRadiansPerDegree, 3, 4},
        {tr("Rest angle q0"), &j.rest_angle, tr("rad"), tr("°"), report_format::kDegreesPerRadian,
         3, 1},
        {tr("Reflex gain R"), &j.reflex_gain, tr("N·m·s/rad"), tr("N·m·s/°"), kRadiansPerDegree, 3,
         4},
        {tr("Reflex threshold v_th"), &j.reflex_threshold, tr("rad/s"), tr("°/s"),
         report_format::kDegreesPerRadian, 2, 0},
    };
    std::vector<QStringList> out;
    for (const Row& r : rows) {
        const bool magnitude = r.figure != &j.rest_angle;
        out.push_back({r.name, interval(*r.figure, 1.0, r.si_decimals, r.si_unit, magnitude),
                       interval(*r.figure, r.clinical_scale, r.clinical_decimals, r.clinical_unit,
                                magnitude)});
    }
    return out;
}

std::vector<bool> ImpedanceText::rowsNotReliable(const db::StoredJointImpedance& j) {
    return {report::notReliable(j.stiffness), report::notReliable(j.damping), false,
            report::notReliable(j.reflex_gain), report::notReliable(j.reflex_threshold)};
}

QString ImpedanceText::range(const db::StoredJointImpedance& j) {
    if (!j.range) return {};
    const db::StoredRange& r = *j.range;
    const double deg = report_format::kDegreesPerRadian;
    return tr("Range at %1 N m: %2° (%3) to %4° (%5), %6°")
        .arg(number(r.end_feel_torque, 1), number(r.low.angle * deg, 1), endWords(r.low.ended_by),
             number(r.high.angle * deg, 1), endWords(r.high.ended_by), number(r.range() * deg, 1));
}

QString ImpedanceText::fitLine(const db::StoredJointImpedance& j) {
    QString line = tr("R² %1 · %2 samples")
                       .arg(number(j.r2, 3), QLocale().toString(static_cast<qlonglong>(j.samples)));
    if (j.catch_angle)
        line += tr(" · catch angle %1°")
                    .arg(number(*j.catch_angle * report_format::kDegreesPerRadian, 1));
    if (j.single_speed_band)
        line += tr(" · one speed band only (an ordinary session): wider intervals");
    return line;
}

QString ImpedanceText::reason(const db::StoredJointImpedance& j) {
    const db::NotFittedReason& r = j.reason;
    const QString joint = jointInSentence(r.joint);
    switch (r.code) {
        case db::NotFittedCode::None:
        case db::NotFittedCode::TextOnly:
            break;
        case db::NotFittedCode::NoSamples:
            return tr("no samples of %1 while the session ran").arg(joint);
        case db::NotFittedCode::TooSlow:
            return tr("too slow: %1 never moved faster than %2 rad/s (a fit needs more than %3 "
                      "rad/s)")
                .arg(joint, number(r.measured, 3), limit(r.needed));
        case db::NotFittedCode::TooShort:
            return tr("too short: %1 moved for %2 s (a fit needs at least %3 s of motion)")
                .arg(joint, number(r.measured, 1), limit(r.needed));
        case db::NotFittedCode::TooSmallRange:
            return tr("too small a range: %1 moved through %2 rad (a fit needs at least %3 rad)")
                .arg(joint, number(r.measured, 3), limit(r.needed));
        case db::NotFittedCode::NoResult:
            return tr("the fit gave no result");
        case db::NotFittedCode::EstimateFailed:
            return tr("the estimate failed (its log could not be read or fitted)");
        case db::NotFittedCode::TooStiff:
            return tr("too stiff to stretch far enough: %1 reached %2° of range, where it "
                      "resisted with %3 N m (a fit needs at least %4°)")
                .arg(joint, number(r.measured * report_format::kDegreesPerRadian, 1),
                     number(r.torque, 1), number(r.needed * report_format::kDegreesPerRadian, 1));
    }
    return QString::fromStdString(j.why_not);
}

QString ImpedanceText::notFitted(const db::StoredJointImpedance& j) {
    return tr("Could not be fitted: %1").arg(reason(j));
}

QString ImpedanceText::notEstimated(const services::ImpedanceNotEstimated& why) {
    switch (why.code) {
        case services::NotEstimatedCode::None:
            return {};
        case services::NotEstimatedCode::FileMoved:
            return tr("the database file was removed or replaced while the session ran");
        case services::NotEstimatedCode::NotCompleted:
            return tr("only completed sessions are fitted");
        case services::NotEstimatedCode::StoreFailed:
            return tr("the estimate could not be stored in the database");
    }
    return {};
}

QString ImpedanceText::tableHeader(int column) {
    switch (column) {
        case 0:
            return tr("Figure (95 % interval)");
        case 1:
            return tr("SI units");
        default:
            return tr("Clinical units");
    }
}

}  // namespace exo::ui
