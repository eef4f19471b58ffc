#pragma once
// One long job at a time off the GUI thread (the Device page's homing, drive reading and
// station check): a std::thread runs it, its result comes back to the GUI thread by a queued
// call, and the object's destructor first calls `stop` (an emergency stop, a cancel flag)
// and then waits for it. The GUI never waits on a running job otherwise.
#include <functional>
#include <memory>
#include <thread>
#include <utility>

#include <QMetaObject>
#include <QObject>

namespace exo::ui {

class BackgroundTask : public QObject {
    Q_OBJECT
  public:
    explicit BackgroundTask(QObject* parent = nullptr) : QObject(parent) {}
    ~BackgroundTask() override {
        if (stop_) stop_();
        if (thread_.joinable()) thread_.join();
    }

    bool running() const { return running_; }

    // False (nothing started) while a job runs. `stop` is what the destructor calls first.
    template <typename T>
    bool start(std::function<T()> job, std::function<void(T)> done,
               std::function<void()> stop = {}) {
        if (running_) return false;
        if (thread_.joinable()) thread_.join();  // the last one has delivered
        running_ = true;
        stop_ = std::move(stop);
        thread_ = std::thread([this, job = std::move(job), done = std::move(done)] {
            auto result = std::make_shared<T>(job());
            QMetaObject::invokeMethod(
                this,
                [this, done, result] {
                    thread_.join();  // it has returned from its body: this does not wait
                    running_ = false;
                    stop_ = nullptr;
                    done(std::move(*result));
                },
                Qt::QueuedConnection);
        });
        return true;
    }

  private:
    std::thread thread_;
    std::function<void()> stop_;
    bool running_ = false;
};

}  // namespace exo::ui
