#include "services/session/live_feed.h"

namespace exo::services {

LiveFeed::LiveFeed(std::size_t sample_capacity, std::size_t event_capacity)
    : samples_(sample_capacity), events_(event_capacity) {}

void LiveFeed::onSample(const TelemetrySample& sample) { samples_.push(sample); }

void LiveFeed::onTimedEvent(const TimedEvent& event) { events_.push(event); }

std::size_t LiveFeed::drain(const std::function<void(const TimedEvent&)>& on_event,
                            const std::function<void(const TelemetrySample&)>& on_sample) {
    TimedEvent event;
    while (events_.pop(event)) {
        if (on_event) on_event(event);
    }
    // Only what is there now: a producer that keeps pushing cannot hold the GUI here.
    std::size_t n = samples_.readAvailable();
    std::size_t drained = 0;
    TelemetrySample sample;
    while (drained < n && samples_.pop(sample)) {
        ++drained;
        if (on_sample) on_sample(sample);
    }
    return drained;
}

}  // namespace exo::services
