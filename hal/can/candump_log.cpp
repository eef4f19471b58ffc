#include "hal/can/candump_log.h"

#include <cmath>
#include <ctime>
#include <stdexcept>

#include <fmt/format.h>

namespace exo::hal {

RecordingCanBus::RecordingCanBus(CanBus& inner, std::size_t ring_capacity)
    : inner_(inner), ring_(ring_capacity) {}

void RecordingCanBus::record(const CanFrame& frame) noexcept {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    ring_.push({frame, static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec)});
}

CanStatus RecordingCanBus::send(const CanFrame& frame) noexcept {
    const CanStatus status = inner_.send(frame);
    if (status == CanStatus::Ok) record(frame);
    return status;
}

CanStatus RecordingCanBus::receive(CanFrame& frame, double deadline) noexcept {
    const CanStatus status = inner_.receive(frame, deadline);
    if (status == CanStatus::Ok && !frame.error) record(frame);
    return status;
}

std::string formatCandumpLine(const LoggedCanFrame& logged, const std::string& interface_name) {
    const CanFrame& f = logged.frame;
    auto seconds = static_cast<long long>(std::floor(logged.wall_time));
    auto micros = std::llround((logged.wall_time - static_cast<double>(seconds)) * 1e6);
    if (micros >= 1000000) {
        ++seconds;
        micros -= 1000000;
    }
    std::string line = fmt::format("({}.{:06d}) {} ", seconds, micros, interface_name);
    line += f.extended ? fmt::format("{:08X}#", f.id & 0x1FFFFFFFu)
                       : fmt::format("{:03X}#", f.id & 0x7FFu);
    if (f.rtr) {
        line += 'R';
    } else {
        for (int i = 0; i < f.dlc && i < 8; ++i) line += fmt::format("{:02X}", f.data[i]);
    }
    return line;
}

CandumpWriter::CandumpWriter(const std::string& path, std::string interface_name,
                             CanFrameRing& ring)
    : path_(path), interface_(std::move(interface_name)), ring_(ring) {
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr)
        throw std::runtime_error(fmt::format("--can-log: cannot create '{}'", path));
}

CandumpWriter::~CandumpWriter() {
    if (file_ != nullptr) std::fclose(file_);
}

void CandumpWriter::drain() {
    if (file_ == nullptr) return;
    LoggedCanFrame logged;
    while (ring_.pop(logged)) {
        const std::string line = formatCandumpLine(logged, interface_);
        std::fputs(line.c_str(), file_);
        std::fputc('\n', file_);
        ++written_;
    }
}

void CandumpWriter::close() {
    drain();
    if (file_ == nullptr) return;
    const bool failed = std::ferror(file_) != 0;
    const bool close_failed = std::fclose(file_) != 0;
    file_ = nullptr;
    if (failed || close_failed)
        throw std::runtime_error(fmt::format("--can-log: writing '{}' failed", path_));
    if (ring_.dropped() > 0) {
        throw std::runtime_error(
            fmt::format("--can-log: {} frames were dropped (ring full)", ring_.dropped()));
    }
}

}  // namespace exo::hal
