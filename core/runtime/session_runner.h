#pragma once
// Runs a SessionLoop on its own thread. A paced session's thread sets itself up first
// (loop_thread_setup.h: SCHED_FIFO within what this login is granted, pinned, its own stack
// and rings locked in memory, never the whole process) and only then is the loop prepared
// (the drives enabled), so that nothing slow comes between the enable and the first cycle.
// The locks go with the loop's end. A log line says what was granted and what to do about
// what was not.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "core/runtime/loop_thread_setup.h"
#include "core/runtime/session_loop.h"

namespace exo {

class SessionRunner {
  public:
    SessionRunner(SessionLoop& loop, const SessionParams& params);
    ~SessionRunner();
    SessionRunner(const SessionRunner&) = delete;
    SessionRunner& operator=(const SessionRunner&) = delete;

    // The thread's set-up (paced), prepare() on the calling thread (throws with the reason;
    // the thread then ends without a cycle), then the loop.
    void start();
    void join();
    bool finished() const noexcept { return loop_.finished(); }
    // What real-time privileges the thread got, in plain words (set by start()).
    const std::string& realtimeReport() const noexcept { return realtime_report_; }
    // The same as data (paced sessions; default-constructed otherwise).
    const LoopThreadSetup& realtimeSetup() const noexcept { return setup_; }

  private:
    enum class Go { Waiting, Run, Quit };
    void startPaced();
    void release(Go go);

    SessionLoop& loop_;
    SessionParams params_;
    std::thread thread_;
    std::string realtime_report_;
    LoopThreadSetup setup_;  // written by the thread before `set_up_`
    std::mutex mutex_;       // the hand-over before the first cycle only, never in the loop
    std::condition_variable changed_;
    bool set_up_ = false;
    Go go_ = Go::Waiting;
};

}  // namespace exo
