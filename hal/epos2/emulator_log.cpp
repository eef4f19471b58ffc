#include "hal/epos2/emulator_log.h"

#include <cstdarg>

namespace exo::hal {

EmulatorLog::EmulatorLog(std::FILE* out, double torque_interval)
    : out_(out), torque_interval_(torque_interval) {
    std::setvbuf(out_, nullptr, _IOLBF, 0);
}

void EmulatorLog::onStateChanged(int node, cia402::State from, cia402::State to,
                                 double time) noexcept {
    std::fprintf(out_, "t=%.6f node=%d state=\"%s\" from=\"%s\"\n", time, node,
                 cia402::stateName(to), cia402::stateName(from));
}

void EmulatorLog::onMasterHeartbeat(int node, double time) noexcept {
    std::fprintf(out_, "t=%.6f node=%d master-heartbeat\n", time, node);
}

void EmulatorLog::noteTorque(const Vec2& torque, double time) noexcept {
    bool started_or_stopped = !logged_torque_;
    for (int j = 0; j < kJoints; ++j) {
        if ((torque[j] == 0.0) != (last_torque_[j] == 0.0)) started_or_stopped = true;
    }
    const bool changed = torque != last_torque_;
    if (!started_or_stopped && !(changed && time - last_torque_time_ >= torque_interval_)) return;
    std::fprintf(out_, "t=%.6f torque shoulder=%.4f elbow=%.4f\n", time, torque[0], torque[1]);
    logged_torque_ = true;
    last_torque_ = torque;
    last_torque_time_ = time;
}

void EmulatorLog::comment(const char* format, ...) noexcept {
    std::fputs("# ", out_);
    va_list args;
    va_start(args, format);
    std::vfprintf(out_, format, args);
    va_end(args);
    std::fputc('\n', out_);
}

}  // namespace exo::hal
