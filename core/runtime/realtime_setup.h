#pragma once
// Real-time privileges for a thread, where the process may have them. A paced loop takes
// them through loop_thread_setup.h (within what this login is granted, its own memory
// locked); these are the pieces.
#include <string>

namespace exo {

// mlockall(MCL_CURRENT | MCL_FUTURE) for the whole process: only for a process that is
// nothing but its loop (drive-emulator). A session locks its own memory (memory_lock.h).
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

}  // namespace exo
