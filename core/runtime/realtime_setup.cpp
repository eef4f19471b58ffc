#include "core/runtime/realtime_setup.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

namespace exo {

bool lockProcessMemory(std::string& why_not) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return true;
    why_not = fmt::format("mlockall failed: {} (needs CAP_IPC_LOCK or a higher RLIMIT_MEMLOCK)",
                          std::strerror(errno));
    return false;
}

bool useFifoScheduling(int priority, std::string& why_not) {
    sched_param param{};
    param.sched_priority = priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc == 0) return true;
    why_not = fmt::format(
        "SCHED_FIFO priority {} refused: {} (needs CAP_SYS_NICE or an "
        "rtprio limit)",
        priority, std::strerror(rc));
    return false;
}

int pinToLastCpu() noexcept {
    const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    if (cpus < 2) return -1;
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<int>(cpus - 1), &set);
    if (pthread_setaffinity_np(pthread_self(), sizeof(set), &set) != 0) return -1;
    return static_cast<int>(cpus - 1);
}

bool keepOffLastCpu() noexcept {
    const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    if (cpus < 2) return false;
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int cpu = 0; cpu < static_cast<int>(cpus - 1); ++cpu) CPU_SET(cpu, &set);
    return pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
}

}  // namespace exo
