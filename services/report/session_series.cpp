#include "services/report/session_series.h"

#include <cmath>

namespace exo::report {

void SessionSeriesDecimator::add(std::span<const TelemetrySample> samples) {
    for (const TelemetrySample& s : samples) {
        if (!std::isfinite(s.t)) continue;
        const auto index = static_cast<std::int64_t>(std::floor(s.t / bucket_));
        if (index != index_) {
            flush();
            index_ = index;
        }
        if (out_.samples == 0) out_.t_first = s.t;
        out_.t_last = s.t;
        ++out_.samples;
        if ((s.flags & kFlagSafeState) != 0u && !out_.controller_stopped_at)
            out_.controller_stopped_at = s.t;
        const ChannelValues values = channelValues(s);
        for (std::size_t c = 0; c < values.size(); ++c) {
            if (!std::isfinite(values[c])) continue;
            if (out_.controller_stopped_at && controllerState(static_cast<SessionChannel>(c)))
                continue;
            Bucket& b = open_[c];
            const Sample p{s.t, values[c]};
            if (!b.used) {
                b = {p, p, true};
                continue;
            }
            if (p.value < b.min.value) b.min = p;
            if (p.value > b.max.value) b.max = p;
        }
    }
}

void SessionSeriesDecimator::flush() {
    for (std::size_t c = 0; c < open_.size(); ++c) {
        Bucket& b = open_[c];
        if (!b.used) continue;
        auto& out = out_.channels[c];
        // Time order inside the bucket, so the polyline never goes back.
        const Sample& first = b.min.t <= b.max.t ? b.min : b.max;
        const Sample& second = b.min.t <= b.max.t ? b.max : b.min;
        out.push_back(first);
        if (second.t != first.t || second.value != first.value) out.push_back(second);
        b.used = false;
    }
}

SessionSeries SessionSeriesDecimator::finish(std::int64_t session_id) {
    flush();
    out_.session_id = session_id;
    return std::move(out_);
}

}  // namespace exo::report
