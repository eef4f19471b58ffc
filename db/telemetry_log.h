#pragma once
// A session's 1 kHz log (chunks, telemetry_chunk_codec.h) and its events.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/metrics/event_clock.h"
#include "core/runtime/session_types.h"
#include "db/connection.h"
#include "db/statement.h"

namespace exo::db {

struct StoredEvent {
    double t = 0.0;
    int code = 0;
    std::string code_name;
    std::optional<int> joint;
    double value1 = 0.0;
    double value2 = 0.0;
    std::string message;
    // The exercise's clock at the event (schema 11); none for an event stored before: it is
    // told by t.
    std::optional<EventTime> time;
};

// Writes one session's log; statements prepared once (the recorder calls it every second).
class TelemetryLogWriter {
  public:
    TelemetryLogWriter(Connection& connection, std::int64_t session_id);

    // Within the caller's transaction.
    void appendChunk(std::span<const TelemetrySample> samples);
    // `time`: the event's exercise clock (EventClock); none: told by its t.
    void appendEvent(const SessionEvent& event, const std::optional<EventTime>& time = {});
    std::int64_t chunksWritten() const { return next_seq_; }

  private:
    std::int64_t session_id_;
    std::int64_t next_seq_ = 0;
    Statement insert_chunk_;
    Statement insert_event_;
};

class TelemetryLogReader {
  public:
    explicit TelemetryLogReader(Connection& connection) : c_(connection) {}

    // Calls `chunk` with each chunk's samples in time order, each with its exercise_time (tau)
    // derived from the samples' states (core/metrics/exercise_clock_replay.h: the log does not
    // store it). Throws DbError for a bad chunk.
    void forEachChunk(std::int64_t session_id,
                      const std::function<void(std::span<const TelemetrySample>)>& chunk) const;
    std::vector<TelemetrySample> readAll(std::int64_t session_id) const;
    std::vector<StoredEvent> events(std::int64_t session_id) const;
    struct Totals {
        std::int64_t chunks = 0;
        std::int64_t samples = 0;
        std::int64_t bytes = 0;  // chunk data as stored
        double t_last = 0.0;
        std::int64_t first_cycle = 0;  // of the first chunk
        std::int64_t last_cycle = -1;  // of the last chunk's last sample
    };
    Totals totals(std::int64_t session_id) const;

  private:
    Connection& c_;
};

}  // namespace exo::db
