#include "db/utc_time.h"

#include <cstdio>
#include <ctime>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>

namespace exo::db {

std::string isoUtc(std::chrono::system_clock::time_point t) {
    using namespace std::chrono;
    const auto ms = duration_cast<milliseconds>(t.time_since_epoch()).count();
    const std::time_t seconds = static_cast<std::time_t>(ms >= 0 ? ms / 1000 : (ms - 999) / 1000);
    const long long milli = ms - static_cast<long long>(seconds) * 1000;
    std::tm tm{};
    gmtime_r(&seconds, &tm);
    return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:03}Z", tm.tm_year + 1900,
                       tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, milli);
}

std::optional<std::chrono::system_clock::time_point> parseIsoUtc(const std::string& text) {
    static const std::regex form(R"((\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2}):(\d{2})(\.(\d{3}))?Z)");
    std::smatch m;
    if (!std::regex_match(text, m, form)) return std::nullopt;
    std::tm tm{};
    tm.tm_year = std::stoi(m[1]) - 1900;
    tm.tm_mon = std::stoi(m[2]) - 1;
    tm.tm_mday = std::stoi(m[3]);
    tm.tm_hour = std::stoi(m[4]);
    tm.tm_min = std::stoi(m[5]);
    tm.tm_sec = std::stoi(m[6]);
    const std::time_t seconds = timegm(&tm);
    const int milli = m[8].matched ? std::stoi(m[8]) : 0;
    return std::chrono::system_clock::from_time_t(seconds) + std::chrono::milliseconds(milli);
}

void checkIsoDateOrTime(const std::string& text) {
    static const std::regex date(R"(\d{4}-\d{2}-\d{2})");
    if (std::regex_match(text, date) || parseIsoUtc(text)) return;
    throw std::invalid_argument(fmt::format(
        "'{}' is not a date: give YYYY-MM-DD or YYYY-MM-DDTHH:MM:SS[.mmm]Z (UTC)", text));
}

}  // namespace exo::db
