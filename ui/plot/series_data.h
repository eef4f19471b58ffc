#pragma once
// The data of one plotted channel: the recent samples at full rate (SampleRing) and,
// optionally, the whole session decimated (BucketHistory). Fed from the GUI thread in
// batches; once built it allocates nothing. reduce() turns a time window into one
// ColumnStats per pixel column, drawing from the full-rate ring when it covers the
// window and from the history otherwise.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "services/report/sample.h"
#include "ui/plot/bucket_history.h"
#include "ui/plot/column_stats.h"
#include "ui/plot/sample_ring.h"

namespace exo::ui {

// What a reduceInto() call reduced, so that the next one merges only the new samples.
struct ReductionState {
    double t0 = 0.0;
    double t1 = 0.0;
    std::size_t columns = 0;
    std::uint64_t appended = 0;
    std::uint64_t clears = 0;
    bool incremental = false;  // the columns came from the full-rate ring
    bool merged = false;       // the last call only merged new samples (or none) into the columns
};

struct SeriesCapacity {
    std::size_t samples = 60'000;  // full rate: 60 s at 1 kHz
    std::size_t buckets = 72'000;  // whole session: 2 h of 100 ms buckets; 0 = no history
    double bucketSeconds = 0.1;
};

class SeriesData {
  public:
    explicit SeriesData(SeriesCapacity capacity = {});

    // A static series (e.g. an exercise preview): exactly these points, no history.
    // Throws std::invalid_argument when points is empty or its times go back.
    static SeriesData fromPoints(std::span<const report::Sample> points);
    // This series becomes fromPoints(points), and its plots know it changed: a canvas that
    // already reduced it reduces it again, even over the same times (an edited preview).
    void replacePoints(std::span<const report::Sample> points);

    // Throws std::invalid_argument when a time is not finite or goes back.
    void append(double t, double value);
    void append(std::span<const report::Sample> batch);
    void clear() noexcept;

    bool empty() const noexcept { return recent_.empty(); }
    // The first time still held (history included) and the newest; 0 when empty.
    double firstTime() const noexcept;
    double lastTime() const noexcept;
    const SampleRing& recent() const noexcept { return recent_; }

    // Merges the samples with t0 <= t <= t1 into columns (columns.size() equal slices of
    // [t0, t1]); columns are reset first. Non-finite values are skipped.
    void reduce(double t0, double t1, std::span<ColumnStats> columns) const noexcept;
    // The same result as reduce(), but when the window and the column count are those of
    // `state` and the window is in the full-rate ring, it only merges the samples appended
    // since: a scrolling plot's window moves once a step, not every frame.
    void reduceInto(double t0, double t1, std::span<ColumnStats> columns,
                    ReductionState& state) const noexcept;

  private:
    bool recentCovers(double t0) const noexcept;
    void reduceRecent(double t0, double t1, std::span<ColumnStats> columns,
                      std::size_t from) const noexcept;
    void reduceHistory(double t0, double t1, std::span<ColumnStats> columns) const noexcept;

    SampleRing recent_;
    std::optional<BucketHistory> history_;
    std::uint64_t appended_ = 0;
    std::uint64_t clears_ = 0;
};

}  // namespace exo::ui
