#include "core/runtime/memory_lock.h"

#include <pthread.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include <fmt/format.h>

namespace exo {
namespace {

std::uintptr_t pageSize() { return static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE)); }

// Whole pages around [data, data + bytes).
MemoryRegion pagesOf(const void* data, std::size_t bytes) {
    const std::uintptr_t page = pageSize();
    const auto begin = reinterpret_cast<std::uintptr_t>(data) & ~(page - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes + page - 1) & ~(page - 1);
    return MemoryRegion{reinterpret_cast<const void*>(begin), end - begin};
}

std::string megabytes(std::size_t bytes) {
    return fmt::format("{:.1f} MB", static_cast<double>(bytes) / (1024.0 * 1024.0));
}

}  // namespace

MemoryLock::~MemoryLock() { unlockAll(); }

bool MemoryLock::lock(const MemoryRegion& region, const char* what) {
    if (region.data == nullptr || region.bytes == 0) return true;
    const MemoryRegion pages = pagesOf(region.data, region.bytes);
    if (mlock(pages.data, pages.bytes) == 0) {
        locked_.push_back(pages);
        locked_bytes_ += pages.bytes;
        return true;
    }
    const int error = errno;
    if (!why_not_.empty()) why_not_ += "; ";
    why_not_ += fmt::format("{} ({}) not locked: {}", what, megabytes(pages.bytes),
                            error == ENOMEM || error == EPERM
                                ? "over this login's locked-memory limit (RLIMIT_MEMLOCK)"
                                : std::strerror(error));
    return false;
}

bool MemoryLock::lockOwnStack(std::size_t bytes, const char* what) {
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) != 0) {
        why_not_ += std::string(why_not_.empty() ? "" : "; ") + what + ": its extent is unknown";
        return false;
    }
    void* base = nullptr;
    std::size_t size = 0;
    pthread_attr_getstack(&attr, &base, &size);
    pthread_attr_destroy(&attr);
    // The stack grows down from base + size; the thread runs near that end.
    const std::size_t n = std::min(bytes, size);
    const auto* top = static_cast<const char*>(base) + size;
    return lock(MemoryRegion{top - n, n}, what);
}

void MemoryLock::unlockAll() noexcept {
    for (const MemoryRegion& r : locked_) munlock(r.data, r.bytes);
    locked_.clear();
    locked_bytes_ = 0;
}

ProcessMemory processMemory() {
    ProcessMemory m;
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        std::size_t kb = 0;
        if (key == "VmRSS:" && status >> kb) m.resident = kb * 1024;
        if (key == "VmLck:" && status >> kb) m.locked = kb * 1024;
    }
    return m;
}

}  // namespace exo
