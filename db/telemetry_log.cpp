#include "db/telemetry_log.h"

#include <cstring>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/metrics/exercise_clock_replay.h"
#include "db/db_error.h"
#include "db/telemetry_chunk_codec.h"

namespace exo::db {

TelemetryLogWriter::TelemetryLogWriter(Connection& c, std::int64_t session_id)
    : session_id_(session_id),
      insert_chunk_(c.prepare(
          "INSERT INTO telemetry_chunk (session_id, seq, first_cycle, sample_count, t_first, "
          "t_last, layout_version, data) VALUES (?, ?, ?, ?, ?, ?, ?, ?)")),
      insert_event_(c.prepare(
          "INSERT INTO session_event (session_id, t, code, code_name, joint, value1, value2, "
          "message, tau, phase, phase_elapsed) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")) {
    // Continue the sequence when a writer is made again for a session with chunks.
    Statement st =
        c.prepare("SELECT coalesce(max(seq) + 1, 0) FROM telemetry_chunk WHERE session_id = ?");
    st.bind(1, session_id);
    st.step();
    next_seq_ = st.getInt(0);
}

void TelemetryLogWriter::appendChunk(std::span<const TelemetrySample> samples) {
    if (samples.empty()) return;
    const std::vector<std::uint8_t> blob = encodeTelemetryChunk(samples);
    insert_chunk_.reset();
    insert_chunk_.bind(1, session_id_).bind(2, next_seq_);
    insert_chunk_.bind(3, static_cast<std::int64_t>(samples.front().cycle));
    insert_chunk_.bind(4, static_cast<std::int64_t>(samples.size()));
    insert_chunk_.bind(5, samples.front().t).bind(6, samples.back().t);
    insert_chunk_.bind(7, static_cast<int>(kTelemetryLayoutVersion));
    insert_chunk_.bind(8, std::span<const std::uint8_t>(blob));
    insert_chunk_.run();
    ++next_seq_;
}

void TelemetryLogWriter::appendEvent(const SessionEvent& e, const std::optional<EventTime>& time) {
    // The message is NUL-terminated within its array; never read past it.
    const std::size_t length = strnlen(e.message.data(), e.message.size());
    insert_event_.reset();
    insert_event_.bind(1, session_id_).bind(2, e.t).bind(3, static_cast<int>(e.code));
    insert_event_.bind(4, toString(e.code));
    if (e.joint >= 0) {
        insert_event_.bind(5, e.joint);
    } else {
        insert_event_.bindNull(5);
    }
    insert_event_.bind(6, e.values[0]).bind(7, e.values[1]);
    insert_event_.bind(8, std::string_view(e.message.data(), length));
    if (time) {
        insert_event_.bind(9, time->tau).bind(10, static_cast<int>(time->phase));
        insert_event_.bind(11, time->phase_elapsed);
    } else {
        insert_event_.bindNull(9).bindNull(10).bindNull(11);
    }
    insert_event_.run();
}

namespace {

// What the session ran its exercise clock with, from its config snapshot: the keys `period`
// and `pause_ramp_time` (written since the log stopped at layout 3 with tau derived), else
// the session section of the config text it recorded, else the built-in defaults.
ExerciseClockParams clockParams(Connection& c, std::int64_t session_id) {
    ExerciseClockParams p;
    Statement st = c.prepare("SELECT config_snapshot FROM session WHERE id = ?");
    st.bind(1, session_id);
    if (!st.step() || st.isNull(0)) return p;
    try {
        const YAML::Node root = YAML::Load(st.getText(0));
        if (!root.IsMap()) return p;
        YAML::Node session;
        if (const YAML::Node text = root["config"]; text && text.IsScalar()) {
            const YAML::Node file = YAML::Load(text.as<std::string>());
            if (file.IsMap()) session = file["session"];
        }
        if (session && session.IsMap()) {
            if (session["period"]) p.period = session["period"].as<double>();
            if (session["pause_ramp_time"]) {
                p.pause_ramp_time = session["pause_ramp_time"].as<double>();
            }
        }
        if (root["period"]) p.period = root["period"].as<double>();
        if (root["pause_ramp_time"]) p.pause_ramp_time = root["pause_ramp_time"].as<double>();
    } catch (const YAML::Exception&) {
        // A snapshot that does not parse: the defaults.
    }
    if (!(p.period > 0.0)) p.period = ExerciseClockParams{}.period;
    if (!(p.pause_ramp_time >= 0.0)) p.pause_ramp_time = ExerciseClockParams{}.pause_ramp_time;
    return p;
}

}  // namespace

void TelemetryLogReader::forEachChunk(
    std::int64_t session_id,
    const std::function<void(std::span<const TelemetrySample>)>& chunk) const {
    // The log stores no tau (layout 3): each sample's is derived here, the one place.
    ExerciseClockReplay clock(clockParams(c_, session_id));
    Statement st =
        c_.prepare("SELECT seq, data FROM telemetry_chunk WHERE session_id = ? ORDER BY seq");
    st.bind(1, session_id);
    while (st.step()) {
        std::vector<TelemetrySample> samples;
        try {
            samples = decodeTelemetryChunk(st.getBlob(1));
        } catch (const DbError& e) {  // the codec does not know which chunk it was given
            throw DbError(fmt::format("database '{}': session {}, chunk {}: {}", c_.path(),
                                      session_id, st.getInt(0), e.what()),
                          e.sqliteCode());
        }
        for (auto& s : samples) s.exercise_time = clock.next(s);
        chunk(samples);
    }
}

std::vector<TelemetrySample> TelemetryLogReader::readAll(std::int64_t session_id) const {
    std::vector<TelemetrySample> all;
    forEachChunk(session_id, [&](std::span<const TelemetrySample> s) {
        all.insert(all.end(), s.begin(), s.end());
    });
    return all;
}

std::vector<StoredEvent> TelemetryLogReader::events(std::int64_t session_id) const {
    Statement st = c_.prepare(
        "SELECT t, code, code_name, joint, value1, value2, message, tau, phase, phase_elapsed "
        "FROM session_event WHERE session_id = ? ORDER BY t, id");
    st.bind(1, session_id);
    std::vector<StoredEvent> out;
    while (st.step()) {
        StoredEvent e;
        e.t = st.getDouble(0);
        e.code = static_cast<int>(st.getInt(1));
        e.code_name = st.getText(2);
        if (!st.isNull(3)) e.joint = static_cast<int>(st.getInt(3));
        e.value1 = st.getDouble(4);
        e.value2 = st.getDouble(5);
        e.message = st.getText(6);
        const auto phase = st.getOptionalInt(8);
        if (!st.isNull(7) && phase && *phase >= 0 && *phase <= kLastClockPhase) {
            e.time = EventTime{st.getDouble(7), static_cast<ClockPhase>(*phase),
                               st.getOptionalDouble(9).value_or(0.0)};
        }
        out.push_back(std::move(e));
    }
    return out;
}

TelemetryLogReader::Totals TelemetryLogReader::totals(std::int64_t session_id) const {
    Statement st = c_.prepare(
        "SELECT count(*), coalesce(sum(sample_count), 0), coalesce(sum(length(data)), 0), "
        "coalesce(max(t_last), 0), coalesce(min(first_cycle), 0), "
        "coalesce(max(first_cycle + sample_count - 1), -1) "
        "FROM telemetry_chunk WHERE session_id = ?");
    st.bind(1, session_id);
    st.step();
    return {st.getInt(0), st.getInt(1), st.getInt(2), st.getDouble(3), st.getInt(4), st.getInt(5)};
}

}  // namespace exo::db
