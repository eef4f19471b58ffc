#pragma once
// Paces the session loop. Wall-clock pacing sleeps to absolute deadlines
// (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME)), so the period does not drift with
// the compute time; free-running pacing returns at once (simulation, tests). The loop
// body is the same in both: only the pacer differs. A late cycle runs at once; deadlines
// already passed by more than a period are skipped (and reported), never caught up.
#include <cstdint>

namespace exo {

double monotonicSeconds() noexcept;

struct WakeUp {
    double deadline = 0.0;  // s, CLOCK_MONOTONIC: when this cycle should have started
    double woke = 0.0;      // s: when it did
    bool overrun = false;   // the previous cycle ended after this cycle's deadline
    // Deadlines passed over entirely: after a stall the loop resumes on the schedule
    // instead of running the missed cycles back to back.
    long skipped = 0;
};

class LoopPacer {
  public:
    // spin_margin: with wall-clock pacing, sleep until this long before the deadline and
    // spin on the clock for the rest. An idle CPU (in a virtual machine above all) wakes
    // late from a sleep; a spinning one does not. Costs that share of the CPU.
    LoopPacer(double period, bool wall_clock, double spin_margin = 0.0) noexcept;
    // Call once before the first cycle.
    void start() noexcept;
    // Waits for the next cycle's deadline.
    WakeUp waitNextCycle() noexcept;
    bool wallClock() const noexcept { return wall_clock_; }
    double period() const noexcept { return period_; }

  private:
    double period_;
    bool wall_clock_;
    double spin_margin_;
    double next_deadline_ = 0.0;
};

}  // namespace exo
