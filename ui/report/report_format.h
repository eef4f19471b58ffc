#pragma once
// Number and text formatting shared by the reports: degrees from radians, optional JSON
// numbers ("—" when absent), the local time of a stored UTC time.
#include <optional>
#include <string>

#include <QString>
#include <nlohmann/json.hpp>

namespace exo::ui::report_format {

// j[key] (index < 0) or j[key][index] when it is a number.
std::optional<double> number(const nlohmann::json& j, const char* key, int index = -1);
// "—" when absent; else the value times `scale` with `decimals` decimals (C locale digits
// in the locale's form).
QString fixed(const std::optional<double>& v, int decimals, double scale = 1.0);
inline constexpr double kDegreesPerRadian = 57.29577951308232;
// Whole years between the birth year and the year of `iso_utc` ("" when unknown).
QString ageAt(int birth_year, const std::string& iso_utc);
QString qs(const std::string& s);

}  // namespace exo::ui::report_format
