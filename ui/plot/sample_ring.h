#pragma once
// The recent samples of one channel at full rate, in a fixed ring (60 s at 1 kHz by
// default): nothing is allocated once it is built. Times never go back; a new session
// clears the ring first.
#include <cstddef>
#include <span>

#include "services/report/sample.h"
#include "ui/plot/fixed_ring.h"

namespace exo::ui {

class SampleRing {
  public:
    explicit SampleRing(std::size_t capacity);

    // Throws std::invalid_argument when t is not finite or earlier than the newest sample.
    void push(double t, double value);
    void clear() noexcept { ring_.clear(); }
    // Holds exactly `samples` (a static series), checked as push() checks them.
    void assign(std::span<const report::Sample> samples);

    std::size_t size() const noexcept { return ring_.size(); }
    std::size_t capacity() const noexcept { return ring_.capacity(); }
    bool empty() const noexcept { return ring_.empty(); }
    const report::Sample& operator[](std::size_t i) const noexcept { return ring_[i]; }
    const report::Sample& oldest() const noexcept { return ring_.oldest(); }
    const report::Sample& newest() const noexcept { return ring_.newest(); }

    // The index of the first sample with t >= time (size() when none), by bisection.
    std::size_t lowerBound(double time) const noexcept;

    // f(sample) for each sample with t0 <= t <= t1, oldest first.
    template <typename F>
    void forEachInWindow(double t0, double t1, F&& f) const {
        const std::size_t from = lowerBound(t0);
        const std::size_t to = upperBound(t1);
        ring_.forEach(from, to, f);
    }
    // f(sample) for the samples [from, to), oldest first.
    template <typename F>
    void forEach(std::size_t from, std::size_t to, F&& f) const {
        ring_.forEach(from, to, f);
    }
    // The index of the first sample with t > time (size() when none).
    std::size_t upperBound(double time) const noexcept;

  private:
    FixedRing<report::Sample> ring_;
};

}  // namespace exo::ui
