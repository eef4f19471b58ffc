#pragma once
// Real-time privileges for the session thread, where the process may have them.
#include <string>

namespace exo {

struct RealtimeSetup {
    bool memory_locked = false;
    bool fifo_scheduling = false;
    std::string message;  // one line for the log: what was and was not granted
};

// mlockall(MCL_CURRENT | MCL_FUTURE) for the process.
bool lockProcessMemory(std::string& why_not);
// SCHED_FIFO at `priority` for the calling thread.
bool useFifoScheduling(int priority, std::string& why_not);
// Pins the calling thread to the machine's last CPU, away from the consumers that the
// scheduler tends to start on CPU 0. Returns the CPU, or -1 when refused.
int pinToLastCpu() noexcept;
// Keeps the calling thread (and every thread it starts from now on) off the last CPU,
// the session thread's: a GUI painting its plots then never competes with the control
// loop for that core. Call it first thing in main(). Returns false (and changes nothing)
// on a single-CPU machine or when refused.
bool keepOffLastCpu() noexcept;
// Both, with one log line that says what happened.
RealtimeSetup setUpRealtimeThread(int priority);

}  // namespace exo
