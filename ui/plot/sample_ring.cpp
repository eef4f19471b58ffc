#include "ui/plot/sample_ring.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace exo::ui {

SampleRing::SampleRing(std::size_t capacity) : ring_(capacity) {}

void SampleRing::push(double t, double value) {
    if (!std::isfinite(t)) {
        throw std::invalid_argument("SampleRing::push: the time is not a finite number");
    }
    if (!ring_.empty() && t < ring_.newest().t) {
        throw std::invalid_argument("SampleRing::push: time " + std::to_string(t) +
                                    " s is earlier than the newest sample (" +
                                    std::to_string(ring_.newest().t) +
                                    " s); times must not go back (clear() for a new session)");
    }
    ring_.push(report::Sample{t, value});
}

void SampleRing::assign(std::span<const report::Sample> samples) {
    for (std::size_t i = 0; i < samples.size(); ++i) {
        if (!std::isfinite(samples[i].t) || (i > 0 && samples[i].t < samples[i - 1].t)) {
            throw std::invalid_argument("SampleRing::assign: sample " + std::to_string(i) +
                                        " has a time that is not finite or goes back (" +
                                        std::to_string(samples[i].t) +
                                        " s); times must be finite and never decrease");
        }
    }
    ring_.assign(samples);
}

std::size_t SampleRing::lowerBound(double time) const noexcept {
    std::size_t lo = 0;
    std::size_t hi = ring_.size();
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (ring_[mid].t < time) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    return lo;
}

std::size_t SampleRing::upperBound(double time) const noexcept {
    std::size_t lo = 0;
    std::size_t hi = ring_.size();
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (ring_[mid].t <= time) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    return lo;
}

}  // namespace exo::ui
