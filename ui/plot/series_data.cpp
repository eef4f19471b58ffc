#include "ui/plot/series_data.h"

#include <cmath>
#include <stdexcept>

namespace exo::ui {

SeriesData::SeriesData(SeriesCapacity capacity) : recent_(capacity.samples) {
    if (capacity.buckets > 0) history_.emplace(capacity.buckets, capacity.bucketSeconds);
}

SeriesData SeriesData::fromPoints(std::span<const Sample> points) {
    if (points.empty()) {
        throw std::invalid_argument("SeriesData::fromPoints: no points; give at least one");
    }
    SeriesData data(SeriesCapacity{points.size(), 0, 0.1});
    data.append(points);
    return data;
}

void SeriesData::append(double t, double value) {
    recent_.push(t, value);  // checks the time first
    if (history_) history_->push(t, value);
}

void SeriesData::append(std::span<const Sample> batch) {
    for (const Sample& s : batch) append(s.t, s.value);
}

void SeriesData::clear() noexcept {
    recent_.clear();
    if (history_) history_->clear();
}

double SeriesData::firstTime() const noexcept {
    if (recent_.empty()) return 0.0;
    if (history_ && !history_->empty()) return std::min((*history_)[0].t0, recent_.oldest().t);
    return recent_.oldest().t;
}

double SeriesData::lastTime() const noexcept { return recent_.empty() ? 0.0 : recent_.newest().t; }

void SeriesData::reduce(double t0, double t1, std::span<ColumnStats> columns) const noexcept {
    for (ColumnStats& c : columns) c = ColumnStats{};
    if (columns.empty() || !(t1 > t0) || recent_.empty()) return;
    const bool recentCovers = recent_.oldest().t <= t0 || recent_.size() < recent_.capacity();
    if (recentCovers || !history_ || history_->empty()) {
        reduceRecent(t0, t1, columns);
    } else {
        reduceHistory(t0, t1, columns);
    }
}

void SeriesData::reduceRecent(double t0, double t1, std::span<ColumnStats> columns) const noexcept {
    const double perSecond = static_cast<double>(columns.size()) / (t1 - t0);
    const std::size_t lastColumn = columns.size() - 1;
    recent_.forEachInWindow(t0, t1, [&](const Sample& s) {
        if (!std::isfinite(s.value)) return;
        auto c = static_cast<std::size_t>((s.t - t0) * perSecond);
        if (c > lastColumn) c = lastColumn;
        columns[c].add(s.value);
    });
}

void SeriesData::reduceHistory(double t0, double t1,
                               std::span<ColumnStats> columns) const noexcept {
    const double perSecond = static_cast<double>(columns.size()) / (t1 - t0);
    const std::size_t lastColumn = columns.size() - 1;
    const double half = history_->bucketSeconds() / 2.0;
    history_->forEach([&](const Bucket& b) {
        const double mid = b.t0 + half;  // a bucket belongs to the column of its middle
        if (mid < t0 || mid > t1) return;
        auto c = static_cast<std::size_t>((mid - t0) * perSecond);
        if (c > lastColumn) c = lastColumn;
        columns[c].add(b.first, b.min, b.max, b.last);
    });
}

}  // namespace exo::ui
