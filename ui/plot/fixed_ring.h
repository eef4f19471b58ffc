#pragma once
// A ring of fixed capacity: its memory is reserved once, in the constructor, and never
// zero-filled: a slot is first written when the ring grows into it, so a ring holds resident
// only the pages it has used (a short session costs little, clear() reuses them without
// writing them again). Pushing into a full ring overwrites the oldest element. Index 0 is the
// oldest element.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace exo::ui {

template <typename T>
class FixedRing {
  public:
    explicit FixedRing(std::size_t capacity) : capacity_(checkedCapacity(capacity)) {
        slots_.reserve(capacity_);  // address space only: the pages come with the first writes
    }

    std::size_t capacity() const noexcept { return capacity_; }
    std::size_t size() const noexcept { return size_; }
    bool empty() const noexcept { return size_ == 0; }
    void clear() noexcept { head_ = size_ = 0; }

    void push(const T& value) noexcept {
        const std::size_t at = (head_ + size_) % capacity_;
        if (at == slots_.size()) {
            slots_.push_back(value);  // growing into the reserve: no allocation
        } else {
            slots_[at] = value;
        }
        if (size_ < capacity_) {
            ++size_;
        } else {
            head_ = (head_ + 1) % capacity_;
        }
    }

    // Holds exactly `values` (at most capacity()), oldest first: one copy, no push per element.
    template <typename Range>
    void assign(const Range& values) {
        if (values.size() > capacity_) {
            throw std::invalid_argument("FixedRing::assign: " + std::to_string(values.size()) +
                                        " elements do not fit a capacity of " +
                                        std::to_string(capacity_));
        }
        slots_.assign(values.begin(), values.end());
        head_ = 0;
        size_ = slots_.size();
    }

    // i in [0, size()): 0 is the oldest element, size() - 1 the newest.
    const T& operator[](std::size_t i) const noexcept { return slots_[(head_ + i) % capacity_]; }
    T& newest() noexcept { return slots_[(head_ + size_ - 1) % capacity_]; }
    const T& newest() const noexcept { return slots_[(head_ + size_ - 1) % capacity_]; }
    const T& oldest() const noexcept { return slots_[head_]; }

    // Calls f(element) for the elements [from, to) in order, over at most two contiguous runs
    // (no modulo per element: this is the hot loop of the plot reduction).
    template <typename F>
    void forEach(std::size_t from, std::size_t to, F&& f) const {
        if (to > size_) to = size_;
        if (from >= to) return;
        const std::size_t n = capacity_;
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

    std::size_t capacity_;
    std::vector<T> slots_;  // grows to capacity_, then stays
    std::size_t head_ = 0;
    std::size_t size_ = 0;
};

}  // namespace exo::ui
