#include "ui/app/common/units.h"

#include <cmath>

#include <QLocale>

namespace exo::ui {

QString formatDegrees(double rad) {
    // -0.4° rounds to "-0°": show 0.
    const double deg = std::round(toDegrees(rad));
    return QLocale().toString(deg == 0.0 ? 0.0 : deg, 'f', 0) + QStringLiteral("°");
}

QString formatNumber(double value, int decimals) {
    return QLocale().toString(value, 'f', decimals);
}

}  // namespace exo::ui
