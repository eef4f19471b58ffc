#pragma once
// A stored session's log reduced for its plots (the History page and the PDF report draw
// the same): every channel the plots show (session_channels.h), as min/max per 10 ms bucket (two
// points a bucket, in the order they happened), so a 10-minute session is 120,000 points a channel
// instead of 600,000 samples. Built on a worker thread from the 1 kHz chunks, then handed to the
// GUI thread whole.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/runtime/session_types.h"
#include "services/report/sample.h"
#include "services/report/session_channels.h"

namespace exo::report {

struct SessionSeries {
    std::int64_t session_id = 0;
    std::int64_t samples = 0;  // read from the log
    double t_first = 0.0;
    double t_last = 0.0;
    std::array<std::vector<Sample>, kSessionChannels> channels;
    // The first sample in the safe state (an e-stop, a trip): the controller no longer ran,
    // so ||s|| and ||W_hat|| end there rather than drop to the zeros it then reported.
    std::optional<double> controller_stopped_at;
    std::string error;  // why the log could not be read; empty when it was

    const std::vector<Sample>& channel(SessionChannel c) const {
        return channels[static_cast<std::size_t>(c)];
    }
};

// Feeds samples in time order; finish() flushes the last bucket.
class SessionSeriesDecimator {
  public:
    explicit SessionSeriesDecimator(double bucket_seconds = 0.01) : bucket_(bucket_seconds) {}
    void add(std::span<const TelemetrySample> samples);
    SessionSeries finish(std::int64_t session_id);

  private:
    struct Bucket {
        Sample min, max;
        bool used = false;
    };
    void flush();

    double bucket_;
    std::int64_t index_ = -1;  // the current bucket's number
    std::array<Bucket, kSessionChannels> open_{};
    SessionSeries out_;
};

}  // namespace exo::report
