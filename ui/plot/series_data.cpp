#include "ui/plot/series_data.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace exo::ui {

SeriesData::SeriesData(SeriesCapacity capacity) : recent_(capacity.samples) {
    if (capacity.buckets > 0) history_.emplace(capacity.buckets, capacity.bucketSeconds);
}

SeriesData SeriesData::fromPoints(std::span<const report::Sample> points) {
    if (points.empty()) {
        throw std::invalid_argument("SeriesData::fromPoints: no points; give at least one");
    }
    SeriesData data(SeriesCapacity{points.size(), 0, 0.1});
    data.recent_.assign(points);  // one copy: a stored session's channel is 10^5 points
    data.appended_ = points.size();
    return data;
}

void SeriesData::replacePoints(std::span<const report::Sample> points) {
    // Counted as a clear: the reductions compare counts, and a plain assignment of a new
    // series with as many points looked like the same series.
    const std::uint64_t clears = clears_ + 1;
    *this = fromPoints(points);
    clears_ = clears;
}

void SeriesData::append(double t, double value) {
    recent_.push(t, value);  // checks the time first
    ++appended_;
    if (history_) history_->push(t, value);
}

void SeriesData::append(std::span<const report::Sample> batch) {
    for (const report::Sample& s : batch) append(s.t, s.value);
}

void SeriesData::clear() noexcept {
    ++clears_;
    recent_.clear();
    if (history_) history_->clear();
}

double SeriesData::firstTime() const noexcept {
    if (recent_.empty()) return 0.0;
    if (history_ && !history_->empty()) return std::min((*history_)[0].t0, recent_.oldest().t);
    return recent_.oldest().t;
}

double SeriesData::lastTime() const noexcept { return recent_.empty() ? 0.0 : recent_.newest().t; }

bool SeriesData::recentCovers(double t0) const noexcept {
    return recent_.oldest().t <= t0 || recent_.size() < recent_.capacity() || !history_ ||
           history_->empty();
}

void SeriesData::reduce(double t0, double t1, std::span<ColumnStats> columns) const noexcept {
    for (ColumnStats& c : columns) c = ColumnStats{};
    if (columns.empty() || !(t1 > t0) || recent_.empty()) return;
    if (recentCovers(t0)) {
        reduceRecent(t0, t1, columns, recent_.lowerBound(t0));
    } else {
        reduceHistory(t0, t1, columns);
    }
}

void SeriesData::reduceInto(double t0, double t1, std::span<ColumnStats> columns,
                            ReductionState& state) const noexcept {
    const std::uint64_t fresh = appended_ - state.appended;
    const bool same = state.incremental && state.t0 == t0 && state.t1 == t1 &&
                      state.columns == columns.size() && state.clears == clears_ &&
                      fresh <= recent_.size() && !recent_.empty() && recentCovers(t0);
    if (same) {
        const std::size_t from = recent_.size() - static_cast<std::size_t>(fresh);
        reduceRecent(t0, t1, columns, std::max(from, recent_.lowerBound(t0)));
    } else {
        reduce(t0, t1, columns);
    }
    const bool stillEmpty = recent_.empty() && state.appended == appended_ &&
                            state.clears == clears_ && state.t0 == t0 && state.t1 == t1 &&
                            state.columns == columns.size();
    state = ReductionState{t0,
                           t1,
                           columns.size(),
                           appended_,
                           clears_,
                           !recent_.empty() && recentCovers(t0),
                           same || stillEmpty};
}

void SeriesData::reduceRecent(double t0, double t1, std::span<ColumnStats> columns,
                              std::size_t from) const noexcept {
    if (columns.empty() || !(t1 > t0)) return;
    const double perSecond = static_cast<double>(columns.size()) / (t1 - t0);
    const std::size_t lastColumn = columns.size() - 1;
    recent_.forEach(from, recent_.upperBound(t1), [&](const report::Sample& s) {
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
