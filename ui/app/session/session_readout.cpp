#include "ui/app/session/session_readout.h"

#include <QCoreApplication>
#include <QLabel>

#include "ui/app/common/units.h"

namespace exo::ui {
QLabel* makeReadoutLabel(QWidget* parent) {
    auto* l = new QLabel(parent);
    l->setObjectName(QStringLiteral("sessionReadout"));
    l->setAccessibleName(
        QCoreApplication::translate("exo::ui::SessionReadout", "Angles and torques now"));
    l->setTextFormat(Qt::PlainText);
    QFont f = l->font();
    f.setPointSizeF(f.pointSizeF() * 1.6);
    f.setBold(true);
    l->setFont(f);
    clearReadout(l);
    return l;
}

void clearReadout(QLabel* label) {
    label->setText(
        QCoreApplication::translate("exo::ui::SessionReadout", "Shoulder  –      Elbow  –"));
}

void updateReadout(QLabel* label, const TelemetrySample& s) {
    const QString joint[kJoints] = {
        QCoreApplication::translate("exo::ui::SessionReadout", "Shoulder"),
        QCoreApplication::translate("exo::ui::SessionReadout", "Elbow")};
    QStringList parts;
    for (int j = 0; j < kJoints; ++j) {
        parts << QCoreApplication::translate("exo::ui::SessionReadout",
                                             "%1  %2° (target %3°)   %4 N m")
                     .arg(joint[j], formatNumber(toDegrees(s.q[j]), 1),
                          formatNumber(toDegrees(s.q_des[j]), 1), formatNumber(s.u[j], 1));
    }
    label->setText(parts.join(QStringLiteral("        ")));
}

}  // namespace exo::ui
