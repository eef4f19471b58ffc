#include "core/io/measurement_csv.h"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

namespace exo {
namespace {

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const auto comma = line.find(',', start);
        fields.push_back(line.substr(start, comma - start));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return fields;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
        s.remove_suffix(1);
    }
    return s;
}

}  // namespace

std::vector<MeasuredRow> readMeasurementCsv(const std::string& path, double dt) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(fmt::format("cannot read '{}'", path));
    std::string line;
    long line_number = 0;
    // Leading "# " lines are comments (`session export` names the units there).
    do {
        if (!std::getline(in, line)) {
            throw std::runtime_error(fmt::format("'{}' is empty: expected a header line", path));
        }
        ++line_number;
    } while (!line.empty() && line.front() == '#');
    constexpr std::array<const char*, 5> kNeeded{"t", "q_1", "q_2", "dq_1", "dq_2"};
    std::array<std::size_t, 5> column{};
    const auto header = splitFields(line);
    for (std::size_t n = 0; n < kNeeded.size(); ++n) {
        std::size_t i = 0;
        while (i < header.size() && trim(header[i]) != kNeeded[n]) ++i;
        if (i == header.size()) {
            throw std::runtime_error(
                fmt::format("{}:{}: missing column '{}' (needed: t, q_1, q_2, dq_1, dq_2)", path,
                            line_number, kNeeded[n]));
        }
        column[n] = i;
    }
    // Optional: the arm's hold (u_hold_1, u_hold_2), both or neither.
    std::array<std::size_t, 2> hold_column{header.size(), header.size()};
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (trim(header[i]) == "u_hold_1") hold_column[0] = i;
        if (trim(header[i]) == "u_hold_2") hold_column[1] = i;
    }
    const bool has_hold = hold_column[0] < header.size() && hold_column[1] < header.size();
    std::vector<MeasuredRow> rows;
    while (std::getline(in, line)) {
        ++line_number;
        if (trim(line).empty()) continue;
        const auto fields = splitFields(line);
        std::array<double, 5> v{};
        for (std::size_t n = 0; n < kNeeded.size(); ++n) {
            if (column[n] >= fields.size()) {
                throw std::runtime_error(fmt::format("{}:{}: the row has {} fields, no '{}'", path,
                                                     line_number, fields.size(), kNeeded[n]));
            }
            const auto text = trim(fields[column[n]]);
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v[n]);
            if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v[n])) {
                throw std::runtime_error(fmt::format("{}:{}: column '{}' is not a number: '{}'",
                                                     path, line_number, kNeeded[n], text));
            }
        }
        MeasuredRow row{v[0], Vec2(v[1], v[2]), Vec2(v[3], v[4])};
        for (int j = 0; has_hold && j < kJoints; ++j) {
            const auto text =
                hold_column[j] < fields.size() ? trim(fields[hold_column[j]]) : std::string_view();
            const auto [end, ec] =
                std::from_chars(text.data(), text.data() + text.size(), row.u_hold[j]);
            if (ec != std::errc() || end != text.data() + text.size() ||
                !std::isfinite(row.u_hold[j])) {
                throw std::runtime_error(
                    fmt::format("{}:{}: column 'u_hold_{}' is not a number: '{}'", path,
                                line_number, j + 1, text));
            }
        }
        if (!rows.empty() && std::fabs(row.t - rows.back().t - dt) > 1e-3 * dt) {
            throw std::runtime_error(fmt::format(
                "{}:{}: t steps from {} to {} s; replay needs one row per {} s control period",
                path, line_number, rows.back().t, row.t, dt));
        }
        rows.push_back(row);
    }
    if (rows.empty()) throw std::runtime_error(fmt::format("'{}' holds no data rows", path));
    return rows;
}

}  // namespace exo
