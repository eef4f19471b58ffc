#include "core/runtime/session_runner.h"

#include <spdlog/spdlog.h>

#include <fmt/format.h>

#include "core/runtime/memory_lock.h"

namespace exo {
namespace {

double mb(std::size_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); }

}  // namespace

SessionRunner::SessionRunner(SessionLoop& loop, const SessionParams& params)
    : loop_(loop), params_(params) {}

SessionRunner::~SessionRunner() {
    release(Go::Quit);  // a thread still waiting for its go ends without a cycle
    join();
}

void SessionRunner::release(Go go) {
    {
        const std::lock_guard<std::mutex> hold(mutex_);
        if (go_ == Go::Waiting) go_ = go;
    }
    changed_.notify_all();
}

void SessionRunner::start() {
    if (params_.realtime) {
        startPaced();
        return;
    }
    loop_.prepare();
    realtime_report_ = "free-running (not paced): no real-time privileges requested";
    thread_ = std::thread([this] { loop_.run(); });
    spdlog::info("session thread: {}", realtime_report_);
}

void SessionRunner::startPaced() {
    const ProcessMemory before = processMemory();
    thread_ = std::thread([this] {
        MemoryLock lock;  // held until the loop ends
        const auto rings = loop_.ringStorage();
        LoopThreadSetup setup = setUpLoopThread(params_.realtime_priority, rings, lock);
        std::unique_lock<std::mutex> hold(mutex_);
        setup_ = std::move(setup);
        set_up_ = true;
        changed_.notify_all();
        changed_.wait(hold, [this] { return go_ != Go::Waiting; });
        const bool run = go_ == Go::Run;
        hold.unlock();
        if (run) loop_.run();
    });
    {
        std::unique_lock<std::mutex> hold(mutex_);
        changed_.wait(hold, [this] { return set_up_; });
    }
    realtime_report_ = setup_.text();
    const ProcessMemory locked = processMemory();
    spdlog::info(
        "session thread: {}; process memory before the session: {:.1f} MB resident, {:.1f} MB "
        "locked; after the loop's set-up: {:.1f} MB resident, {:.1f} MB locked",
        realtime_report_, mb(before.resident), mb(before.locked), mb(locked.resident),
        mb(locked.locked));
    try {
        loop_.prepare();
    } catch (...) {
        release(Go::Quit);
        join();
        throw;
    }
    release(Go::Run);
}

void SessionRunner::join() {
    if (!thread_.joinable()) return;
    thread_.join();
    if (params_.realtime) {
        const ProcessMemory after = processMemory();
        spdlog::info("session thread ended: {:.1f} MB resident, {:.1f} MB locked",
                     mb(after.resident), mb(after.locked));
    }
}

}  // namespace exo
