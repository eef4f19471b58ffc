#include "ui/app/accounts/idle_watcher.h"

#include <QCoreApplication>
#include <QEvent>
#include <QTimer>

namespace exo::ui {
namespace {

bool isUserInput(QEvent::Type type) {
    switch (type) {
        case QEvent::KeyPress:
        case QEvent::MouseButtonPress:
        case QEvent::MouseMove:
        case QEvent::Wheel:
        case QEvent::TouchBegin:
        case QEvent::TabletPress:
            return true;
        default:
            return false;
    }
}

}  // namespace

IdleWatcher::IdleWatcher(std::chrono::milliseconds timeout, QObject* parent)
    : QObject(parent), timeout_(timeout) {
    timer_ = new QTimer(this);
    timer_->setSingleShot(true);
    timer_->setInterval(timeout_);
    connect(timer_, &QTimer::timeout, this, &IdleWatcher::idle);
    QCoreApplication::instance()->installEventFilter(this);
    timer_->start();
}

IdleWatcher::~IdleWatcher() {
    if (QCoreApplication* app = QCoreApplication::instance()) app->removeEventFilter(this);
}

void IdleWatcher::setTimeout(std::chrono::milliseconds timeout) {
    timeout_ = timeout;
    timer_->setInterval(timeout_);
    if (!paused_) timer_->start();
}

void IdleWatcher::pause() {
    paused_ = true;
    timer_->stop();
}

void IdleWatcher::resume() {
    paused_ = false;
    timer_->start();
}

bool IdleWatcher::counting() const { return timer_->isActive(); }

bool IdleWatcher::eventFilter(QObject* watched, QEvent* event) {
    // Restarting a running timer is cheap; this sees every event of the application.
    if (!paused_ && isUserInput(event->type())) timer_->start();
    return QObject::eventFilter(watched, event);
}

}  // namespace exo::ui
