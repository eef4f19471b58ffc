#pragma once
// UTC time stamps as the database writes them: ISO-8601 with milliseconds and 'Z'
// ("2026-12-17T16:40:10.123Z"), which sort as text in time order.
#include <chrono>
#include <optional>
#include <string>

namespace exo::db {

std::string isoUtc(std::chrono::system_clock::time_point t);
// Reads isoUtc's form, with or without the fraction; none for anything else.
std::optional<std::chrono::system_clock::time_point> parseIsoUtc(const std::string& text);
// Throws std::invalid_argument saying the form expected unless `text` is a date
// (YYYY-MM-DD) or an isoUtc time (for --since).
void checkIsoDateOrTime(const std::string& text);

}  // namespace exo::db
