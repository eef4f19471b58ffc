#include "ui/app/session/session_event_list.h"

#include <cmath>

#include <QListWidget>

#include "ui/report/event_clock_text.h"
#include "ui/report/event_text.h"

namespace exo::ui {
namespace {

db::StoredEvent stored(const TimedEvent& timed) {
    const SessionEvent& e = timed.event;
    db::StoredEvent s;
    s.t = e.t;
    s.code = static_cast<int>(e.code);
    s.code_name = toString(e.code);
    if (e.joint >= 0) s.joint = e.joint;
    s.value1 = e.values[0];
    s.value2 = e.values[1];
    s.message = e.message.data();
    s.time = timed.time;
    return s;
}

}  // namespace

void SessionEventList::add(const TimedEvent& event) {
    const bool joined = services::appendEventLine(last_, stored(event));
    if (last_.size() > 1) last_.erase(last_.begin(), last_.end() - 1);
    const services::EventLine& line = last_.back();
    const QString words = EventText::line(line, &EventClockText::at);
    if (words.isEmpty()) {  // an internal step: nothing to show
        last_item_ = nullptr;
        return;
    }
    const QString text =
        QStringLiteral("%1   %2").arg(EventClockText::at(line.event.time, line.event.t), words);
    if (joined && last_item_ != nullptr) {
        last_item_->setText(text);
    } else {
        auto* item = new QListWidgetItem(text, list_);
        last_item_ = item;
        // The message as core wrote it (English), for whoever needs the detail.
        item->setToolTip(QString::fromStdString(line.event.message));
        if (EventText::isTrip(line.event.code)) {
            QFont bold = item->font();
            bold.setBold(true);
            item->setFont(bold);
        }
    }
    list_->scrollToBottom();
}

void SessionEventList::setDisplayDrops(std::uint64_t samples, double tau) {
    if (samples == 0 || samples == drops_shown_) return;
    const QString text =
        QStringLiteral("%1   %2").arg(EventClockText::clock(tau), EventText::displayDrops(samples));
    if (drops_ == nullptr) {
        drops_ = new QListWidgetItem(list_);
        drops_->setForeground(QColor(0xa0, 0x60, 0x00));  // a warning, not a trip
    }
    drops_->setText(text);
    drops_shown_ = samples;
    list_->scrollToBottom();
}

void SessionEventList::clear() {
    last_.clear();
    last_item_ = nullptr;
    drops_ = nullptr;
    drops_shown_ = 0;
    list_->clear();
}

}  // namespace exo::ui
