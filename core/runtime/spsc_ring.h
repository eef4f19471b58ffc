#pragma once
// Bounded single-producer single-consumer rings between the real-time thread and its
// consumers (Boost.Lockfree: wait-free push/pop, storage allocated once at
// construction). A full ring drops the new item and counts it: the loop never blocks.
// The storage's address is kept (storage()) so that the loop's thread locks it in memory.
#include <atomic>
#include <cstdint>

#include <boost/lockfree/spsc_queue.hpp>

#include "core/runtime/memory_region.h"
#include "core/runtime/session_types.h"

namespace exo {

template <typename T>
class SpscRing {
  public:
    explicit SpscRing(std::size_t capacity) : queue_(capacity, RegionAllocator<T>(&storage_)) {}

    // Producer side (real-time): false when full; the drop is counted.
    bool push(const T& item) noexcept {
        if (queue_.push(item)) return true;
        dropped_.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    // Consumer side.
    bool pop(T& item) noexcept { return queue_.pop(item); }
    std::size_t readAvailable() const noexcept { return queue_.read_available(); }
    // Producer side: how many pushes would succeed now.
    std::size_t writeAvailable() const noexcept { return queue_.write_available(); }
    std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
    // The ring's one block of storage.
    const MemoryRegion& storage() const noexcept { return storage_; }

  private:
    MemoryRegion storage_;  // before queue_: its allocator writes it
    boost::lockfree::spsc_queue<T, boost::lockfree::allocator<RegionAllocator<T>>> queue_;
    std::atomic<std::uint64_t> dropped_{0};
};

using TelemetryRing = SpscRing<TelemetrySample>;
using EventRing = SpscRing<SessionEvent>;

}  // namespace exo
