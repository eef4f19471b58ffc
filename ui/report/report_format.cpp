#include "ui/report/report_format.h"

#include <cmath>

#include <QDateTime>
#include <QLocale>

namespace exo::ui::report_format {

std::optional<double> number(const nlohmann::json& j, const char* key, int index) {
    if (!j.is_object()) return std::nullopt;
    const auto it = j.find(key);
    if (it == j.end()) return std::nullopt;
    const nlohmann::json* v = &*it;
    if (index >= 0) {
        const auto i = static_cast<std::size_t>(index);
        if (!it->is_array() || it->size() <= i) return std::nullopt;
        v = &(*it)[i];
    }
    if (!v->is_number()) return std::nullopt;
    return v->get<double>();
}

QString fixed(const std::optional<double>& v, int decimals, double scale) {
    if (!v || !std::isfinite(*v)) return QStringLiteral("—");
    const double x = *v * scale;
    // -0.000 reads as a sign error: print 0.
    const double shown = std::fabs(x) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : x;
    return QLocale().toString(shown, 'f', decimals);
}

QString ageAt(int birth_year, const std::string& iso_utc) {
    const QDateTime t = QDateTime::fromString(qs(iso_utc), Qt::ISODateWithMs);
    if (!t.isValid() || birth_year <= 0) return QString();
    return QString::number(t.date().year() - birth_year);
}

QString qs(const std::string& s) { return QString::fromStdString(s); }

}  // namespace exo::ui::report_format
