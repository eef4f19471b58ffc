#pragma once
// Runs a SessionLoop on its own thread: memory locked and SCHED_FIFO when the session
// is paced and the process may, with a log line saying what was granted.
#include <atomic>
#include <string>
#include <thread>

#include "core/runtime/session_loop.h"

namespace exo {

class SessionRunner {
  public:
    SessionRunner(SessionLoop& loop, const SessionParams& params);
    ~SessionRunner();
    SessionRunner(const SessionRunner&) = delete;
    SessionRunner& operator=(const SessionRunner&) = delete;

    // prepare() on the calling thread (throws with the reason), then starts the thread.
    void start();
    void join();
    bool finished() const noexcept { return loop_.finished(); }
    // What real-time privileges the thread got (set before the loop's first cycle).
    const std::string& realtimeReport() const noexcept { return realtime_report_; }

  private:
    SessionLoop& loop_;
    SessionParams params_;
    std::thread thread_;
    std::string realtime_report_;
    std::string fifo_refused_;  // written by the thread before `started_`
    int pinned_cpu_ = -1;       // likewise
    std::atomic<bool> started_{false};
};

}  // namespace exo
