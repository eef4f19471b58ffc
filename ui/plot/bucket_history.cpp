#include "ui/plot/bucket_history.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace exo::ui {

namespace {
double checkedBucketSeconds(double seconds) {
    if (!(seconds > 0.0) || !std::isfinite(seconds)) {
        throw std::invalid_argument(
            "BucketHistory: the bucket width must be a positive number of seconds (e.g. 0.1)");
    }
    return seconds;
}
}  // namespace

BucketHistory::BucketHistory(std::size_t capacity, double bucketSeconds)
    : ring_(capacity), bucketSeconds_(checkedBucketSeconds(bucketSeconds)) {}

void BucketHistory::clear() noexcept {
    ring_.clear();
    openIndex_ = 0;
}

void BucketHistory::push(double t, double value) noexcept {
    if (!std::isfinite(value)) return;
    // The epsilon keeps 0.6 s in bucket 6 although 0.6 / 0.1 is 5.999... in binary.
    const auto index = static_cast<std::int64_t>(std::floor(t / bucketSeconds_ + 1e-9));
    const auto v = static_cast<float>(value);
    if (ring_.empty() || index != openIndex_) {
        openIndex_ = index;
        ring_.push(Bucket{static_cast<double>(index) * bucketSeconds_, v, v, v, v});
        return;
    }
    Bucket& open = ring_.newest();
    open.min = std::min(open.min, v);
    open.max = std::max(open.max, v);
    open.last = v;
}

}  // namespace exo::ui
