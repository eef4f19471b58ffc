#pragma once
// Where a buffer of the real-time loop lives, so that the loop's thread can lock exactly it
// (memory_lock.h) instead of the whole process. RegionAllocator is std::allocator that notes
// the one block it allocates: the SPSC rings' storage (spsc_ring.h) is found this way.
#include <cstddef>
#include <memory>

namespace exo {

struct MemoryRegion {
    const void* data = nullptr;
    std::size_t bytes = 0;
};

template <typename T>
class RegionAllocator {
  public:
    using value_type = T;

    explicit RegionAllocator(MemoryRegion* region) noexcept : region_(region) {}
    template <typename U>
    RegionAllocator(const RegionAllocator<U>& other) noexcept : region_(other.region()) {}

    T* allocate(std::size_t n) {
        T* p = std::allocator<T>().allocate(n);
        if (region_ != nullptr) *region_ = MemoryRegion{p, n * sizeof(T)};
        return p;
    }
    void deallocate(T* p, std::size_t n) noexcept { std::allocator<T>().deallocate(p, n); }

    MemoryRegion* region() const noexcept { return region_; }
    template <typename U>
    bool operator==(const RegionAllocator<U>& other) const noexcept {
        return region_ == other.region();
    }

  private:
    MemoryRegion* region_;
};

}  // namespace exo
