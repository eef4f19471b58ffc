#pragma once
// The whole session of one channel, decimated: per time bucket (100 ms by default) the
// first, lowest, highest and last value, in a fixed ring (2 h by default, 72,000 buckets,
// about 1.7 MB). The plot draws from it when the window reaches further back than the
// full-rate ring. Non-finite values are skipped.
#include <cstddef>
#include <cstdint>

#include "ui/plot/fixed_ring.h"

namespace exo::ui {

struct Bucket {
    double t0 = 0.0;  // the bucket's start time (s)
    float first = 0.0F;
    float min = 0.0F;
    float max = 0.0F;
    float last = 0.0F;
};

class BucketHistory {
  public:
    // Throws std::invalid_argument when bucketSeconds is not > 0 or capacity is 0.
    BucketHistory(std::size_t capacity, double bucketSeconds);

    // Times must not go back (the caller, SeriesData, checks them).
    void push(double t, double value) noexcept;
    void clear() noexcept;

    double bucketSeconds() const noexcept { return bucketSeconds_; }
    std::size_t size() const noexcept { return ring_.size(); }
    bool empty() const noexcept { return ring_.empty(); }
    const Bucket& operator[](std::size_t i) const noexcept { return ring_[i]; }

    template <typename F>
    void forEach(F&& f) const {
        ring_.forEach(0, ring_.size(), f);
    }

  private:
    FixedRing<Bucket> ring_;
    double bucketSeconds_;
    std::int64_t openIndex_ = 0;  // the bucket number (t / bucketSeconds) of the newest bucket
};

}  // namespace exo::ui
