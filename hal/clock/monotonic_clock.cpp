#include "hal/clock/monotonic_clock.h"

#include <ctime>

namespace exo::hal {

double SystemMonotonicClock::now() const noexcept {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

const MonotonicClock& systemMonotonicClock() noexcept {
    static const SystemMonotonicClock clock;
    return clock;
}

}  // namespace exo::hal
