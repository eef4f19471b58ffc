#include "ui/app/session_event_list.h"

#include <cmath>

#include <QListWidget>

namespace exo::ui {
namespace {

// mm:ss.t of the exercise's clock; on the approach before it (t < 0) with a minus.
QString clock(double t) {
    const long tenths = static_cast<long>(std::abs(t) * 10.0);
    return QStringLiteral("%1%2:%3.%4")
        .arg(t < 0.0 && tenths > 0 ? QStringLiteral("-") : QString())
        .arg(tenths / 600, 2, 10, QLatin1Char('0'))
        .arg((tenths / 10) % 60, 2, 10, QLatin1Char('0'))
        .arg(tenths % 10);
}

db::StoredEvent stored(const SessionEvent& e) {
    db::StoredEvent s;
    s.t = e.t;
    s.code = static_cast<int>(e.code);
    s.code_name = toString(e.code);
    if (e.joint >= 0) s.joint = e.joint;
    s.value1 = e.values[0];
    s.value2 = e.values[1];
    s.message = e.message.data();
    return s;
}

}  // namespace

void SessionEventList::add(const SessionEvent& event) {
    const bool joined = services::appendEventLine(last_, stored(event));
    if (last_.size() > 1) last_.erase(last_.begin(), last_.end() - 1);
    const services::EventLine& line = last_.back();
    const QString text =
        line.stalls > 1 ? tr("%1   %2 stalls of the control loop from %3 to %4, the longest %5 ms")
                              .arg(clock(line.event.t))
                              .arg(line.stalls)
                              .arg(clock(line.event.t), clock(line.last_t))
                              .arg(qRound(line.longest_s * 1e3))
                        : QStringLiteral("%1   %2").arg(clock(line.event.t),
                                                        QString::fromStdString(line.event.message));
    if (joined && list_->count() > 0)
        list_->item(list_->count() - 1)->setText(text);
    else
        list_->addItem(text);
    list_->scrollToBottom();
}

void SessionEventList::clear() {
    last_.clear();
    list_->clear();
}

}  // namespace exo::ui
