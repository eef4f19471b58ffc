#pragma once
// A ring of fixed capacity: every slot is allocated once, in the constructor; pushing into
// a full ring overwrites the oldest element. Index 0 is the oldest element.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace exo::ui {

template <typename T>
class FixedRing {
  public:
    explicit FixedRing(std::size_t capacity) : slots_(checkedCapacity(capacity)) {}

    std::size_t capacity() const noexcept { return slots_.size(); }
    std::size_t size() const noexcept { return size_; }
    bool empty() const noexcept { return size_ == 0; }
    void clear() noexcept { head_ = size_ = 0; }

    void push(const T& value) noexcept {
        slots_[(head_ + size_) % slots_.size()] = value;
        if (size_ < slots_.size()) {
            ++size_;
        } else {
            head_ = (head_ + 1) % slots_.size();
        }
    }

    // i in [0, size()): 0 is the oldest element, size() - 1 the newest.
    const T& operator[](std::size_t i) const noexcept {
        return slots_[(head_ + i) % slots_.size()];
    }
    T& newest() noexcept { return slots_[(head_ + size_ - 1) % slots_.size()]; }
    const T& newest() const noexcept { return slots_[(head_ + size_ - 1) % slots_.size()]; }
    const T& oldest() const noexcept { return slots_[head_]; }

    // Calls f(element) for the elements [from, to) in order, over at most two contiguous runs
    // (no modulo per element: this is the hot loop of the plot reduction).
    template <typename F>
    void forEach(std::size_t from, std::size_t to, F&& f) const {
        if (to > size_) to = size_;
        if (from >= to) return;
        const std::size_t n = slots_.size();
        std::size_t begin = (head_ + from) % n;
        std::size_t count = to - from;
        const std::size_t firstRun = count < n - begin ? count : n - begin;
        for (std::size_t i = 0; i < firstRun; ++i) f(slots_[begin + i]);
        for (std::size_t i = 0; i < count - firstRun; ++i) f(slots_[i]);
    }

  private:
    static std::size_t checkedCapacity(std::size_t capacity) {
        if (capacity == 0) {
            throw std::invalid_argument(
                "FixedRing: capacity is 0; give the number of elements to keep (at least 1)");
        }
        return capacity;
    }

    std::vector<T> slots_;
    std::size_t head_ = 0;
    std::size_t size_ = 0;
};

}  // namespace exo::ui
