#pragma once
// The patient's joint impedance in the therapist's words, for the Session page's result
// card, the Subjects page's trend and the reports alike: figure names, SI and clinical units
// (N·m/° beside N·m/rad, as the Lokomat's L-STIFF reports stiffness), each figure with its
// 95 % interval, the fit's R², or why a joint could not be fitted.
#include <QCoreApplication>
#include <QString>
#include <QStringList>
#include <vector>

#include "db/impedance_repository.h"
#include "services/report/impedance_trend.h"
#include "services/session/impedance_not_estimated.h"

namespace exo::ui {

class ImpedanceText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::ImpedanceText)
  public:
    static QString jointName(int joint);  // "Shoulder", "Elbow"
    // "Shoulder stiffness K", ...
    static QString figureTitle(int joint, report::ImpedanceQuantity quantity);
    static QString symbol(report::ImpedanceQuantity quantity);  // K, B, R, ROM
    static QString siUnit(report::ImpedanceQuantity quantity);  // the range: in degrees
    static QString number(double value, int decimals);          // the locale's digits

    // One row per figure: name, "value [low, high] SI unit", the same in clinical units. An
    // interval of zero width (a noiseless simulation) is no interval: the figure alone, said
    // so; one wider than the figure ends in "not reliable" (figureNotReliable: shown greyed).
    static std::vector<QStringList> figureRows(const db::StoredJointImpedance& joint);
    // figureRows' rows that are not reliable, in the same order.
    static std::vector<bool> rowsNotReliable(const db::StoredJointImpedance& joint);
    // "Range at 10.0 N m: -22.9° (edge of the allowed range) to 53.4° (end-feel), 76.3°": the
    // passive range of motion at the end-feel torque; empty when it was not measured.
    static QString range(const db::StoredJointImpedance& joint);
    // "R² 0.97 · 42 000 samples", with the catch angle when there is one and the
    // single-speed-band caveat when it applies.
    static QString fitLine(const db::StoredJointImpedance& joint);
    // Why the joint was not fitted, worded from its code with its figures in the locale's
    // digits ("too slow: the elbow never moved faster than 0.031 rad/s ..."); a row stored
    // before the codes (TextOnly) in its stored words.
    static QString reason(const db::StoredJointImpedance& joint);
    // "Could not be fitted: <reason>".
    static QString notFitted(const db::StoredJointImpedance& joint);
    // Why a session's impedance was not estimated at its end (the result card).
    static QString notEstimated(const services::ImpedanceNotEstimated& why);
    static QString tableHeader(int column);  // Figure, SI units, clinical units
};

}  // namespace exo::ui
