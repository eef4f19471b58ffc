#pragma once
// Every frame a CanBus sends and receives, in candump's log format
// "(seconds.microseconds) iface ID#DATA" (ID in hex: 3 digits standard, 8 extended;
// "R" for a remote frame), readable by canplayer, log2asc and people. The real-time
// side only copies frames into a preallocated lock-free ring (RecordingCanBus); the
// file is written from the non-real-time side (CandumpWriter::drain), e.g. once per
// step by a StepObserver or after the session. A full ring drops and counts frames.
#include <cstdio>
#include <string>

#include "core/runtime/spsc_ring.h"
#include "core/runtime/step_observer.h"
#include "hal/can/can_bus.h"

namespace exo::hal {

struct LoggedCanFrame {
    CanFrame frame;
    double wall_time = 0.0;  // s since the epoch (CLOCK_REALTIME), like candump -l
};

using CanFrameRing = SpscRing<LoggedCanFrame>;

// A CanBus that forwards to `inner` and records every frame that went out or came in.
class RecordingCanBus final : public CanBus {
  public:
    RecordingCanBus(CanBus& inner, std::size_t ring_capacity);

    CanStatus send(const CanFrame& frame) noexcept override;
    CanStatus receive(CanFrame& frame, double deadline) noexcept override;
    void setFilters(const CanFilter* filters, int count) override {
        inner_.setFilters(filters, count);
    }
    const CanBusCounters& counters() const noexcept override { return inner_.counters(); }
    const MonotonicClock& clock() const noexcept override { return inner_.clock(); }

    CanFrameRing& ring() noexcept { return ring_; }

  private:
    void record(const CanFrame& frame) noexcept;
    CanBus& inner_;
    CanFrameRing ring_;
};

// One log line without the newline.
std::string formatCandumpLine(const LoggedCanFrame& logged, const std::string& interface_name);

class CandumpWriter final : public StepObserver {
  public:
    // Throws std::runtime_error when the file cannot be created.
    CandumpWriter(const std::string& path, std::string interface_name, CanFrameRing& ring);
    ~CandumpWriter() override;
    CandumpWriter(const CandumpWriter&) = delete;
    CandumpWriter& operator=(const CandumpWriter&) = delete;

    // Writes everything queued so far. Not real-time.
    void drain();
    void onStep(const StepRecord&) override { drain(); }
    // Drains, closes, and throws if writing failed; reports frames the ring dropped.
    void close();
    std::uint64_t written() const noexcept { return written_; }

  private:
    std::string path_;
    std::string interface_;
    CanFrameRing& ring_;
    std::FILE* file_ = nullptr;
    std::uint64_t written_ = 0;
};

}  // namespace exo::hal
