#include "core/runtime/session_runner.h"

#include <spdlog/spdlog.h>

#include <fmt/format.h>

#include "core/runtime/realtime_setup.h"

namespace exo {

SessionRunner::SessionRunner(SessionLoop& loop, const SessionParams& params)
    : loop_(loop), params_(params) {}

SessionRunner::~SessionRunner() { join(); }

void SessionRunner::start() {
    loop_.prepare();
    if (params_.realtime) {
        std::string why_not;
        const bool locked = lockProcessMemory(why_not);
        realtime_report_ = locked ? "memory locked" : "memory NOT locked: " + why_not;
    } else {
        realtime_report_ = "free-running (not paced): no real-time privileges requested";
    }
    thread_ = std::thread([this] {
        if (params_.realtime) {
            std::string why_not;
            // The thread sets its own policy before its first cycle; nothing is logged here.
            if (!useFifoScheduling(params_.realtime_priority, why_not)) {
                fifo_refused_ = why_not;
            }
            pinned_cpu_ = pinToLastCpu();
        }
        started_.store(true, std::memory_order_release);
        loop_.run();
    });
    while (!started_.load(std::memory_order_acquire)) std::this_thread::yield();
    if (params_.realtime) {
        realtime_report_ += fifo_refused_.empty()
                                ? fmt::format("; SCHED_FIFO priority {}", params_.realtime_priority)
                                : "; normal scheduling: " + fifo_refused_;
        realtime_report_ += pinned_cpu_ >= 0 ? fmt::format("; pinned to CPU {}", pinned_cpu_)
                                             : std::string("; not pinned");
    }
    spdlog::info("session thread: {}", realtime_report_);
}

void SessionRunner::join() {
    if (thread_.joinable()) thread_.join();
}

}  // namespace exo
