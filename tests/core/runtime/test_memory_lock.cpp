// The loop's own memory locked, not the whole process (issue 27): what MemoryLock locks shows
// in the process's VmLck and goes when it is released; the words when real-time scheduling is
// not granted say what to do.
#include <sys/resource.h>

#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/runtime/memory_lock.h"
#include "core/runtime/realtime_grant.h"
#include "core/runtime/spsc_ring.h"

namespace exo {
namespace {

bool mayLock(std::size_t bytes) {
    rlimit r{};
    return getrlimit(RLIMIT_MEMLOCK, &r) == 0 &&
           (r.rlim_cur == RLIM_INFINITY || r.rlim_cur >= bytes);
}

}  // namespace

TEST(MemoryLock, LocksTheRegionsGivenAndReleasesThem) {
    constexpr std::size_t kBytes = 1024 * 1024;
    if (!mayLock(2 * kBytes + kLoopStackLockBytes)) GTEST_SKIP() << "RLIMIT_MEMLOCK too low here";
    std::vector<char> buffer(kBytes);
    const std::size_t before = processMemory().locked;
    // On a thread of its own, as the loop's: its whole stack is mapped (the main thread's
    // grows on demand).
    std::thread([&] {
        MemoryLock lock;
        ASSERT_TRUE(lock.lock(MemoryRegion{buffer.data(), buffer.size()}, "the buffer"))
            << lock.whyNot();
        ASSERT_TRUE(lock.lockOwnStack(kLoopStackLockBytes)) << lock.whyNot();
        EXPECT_GE(lock.lockedBytes(), kBytes + kLoopStackLockBytes);
        EXPECT_TRUE(lock.whyNot().empty());
        // Only what was asked for: not the process (whose mapping is far larger).
        const std::size_t locked = processMemory().locked - before;
        EXPECT_GE(locked, kBytes + kLoopStackLockBytes);
        EXPECT_LT(locked, kBytes + kLoopStackLockBytes + 64 * 1024);
    }).join();
    EXPECT_EQ(processMemory().locked, before);
}

TEST(MemoryLock, TheRingsNameTheirOneBlockOfStorage) {
    SpscRing<TelemetrySample> ring(1000);
    const MemoryRegion& r = ring.storage();
    ASSERT_NE(r.data, nullptr);
    // boost's ring keeps one slot free: capacity + 1 items.
    EXPECT_GE(r.bytes, 1000 * sizeof(TelemetrySample));
    EXPECT_LE(r.bytes, 1002 * sizeof(TelemetrySample));
}

TEST(RealtimeGrant, TheAdviceSaysWhatToDo) {
    RealtimeGrant g;
    g.user = "anna";
    g.advice = RealtimeAdvice::JoinGroup;
    EXPECT_NE(realtimeAdviceText(g).find("sudo adduser anna exorehab"), std::string::npos)
        << realtimeAdviceText(g);
    g.advice = RealtimeAdvice::InstallRule;
    EXPECT_NE(realtimeAdviceText(g).find(kRealtimeLimitsFile), std::string::npos);
    g.advice = RealtimeAdvice::LimitsNotApplied;
    EXPECT_NE(realtimeAdviceText(g).find("pam_limits"), std::string::npos);
    g.advice = RealtimeAdvice::None;
    EXPECT_TRUE(realtimeAdviceText(g).empty());
}

}  // namespace exo
