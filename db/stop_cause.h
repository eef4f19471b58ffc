#pragma once
// Who asked for a session's smooth stop (schema 11): the therapist, or the application itself.
// The session service claims it when the stop is posted (services::SessionControl) and writes
// it into the loop's stop_requested event as its value1 before the event is stored, so that
// every list words that stop by who asked for it. Stored as integers: never renumber.
#include <string_view>

namespace exo::db {

enum class StopCause : int {
    Unknown = 0,          // an event stored before schema 11 (then: the therapist's Stop)
    Therapist = 1,        // the Stop button, the CLI, --inject stop@S
    RecordingFailed = 2,  // the recorder could not keep the session
    WindowSilent = 3,     // the application window stopped responding
    Quit = 4,             // the application was closed during the session
    AssessmentDone = 5,   // the assessment's last stretch ended before its planned time
};

inline constexpr int kLastStopCause = static_cast<int>(StopCause::AssessmentDone);

// A stored value1 as a cause (anything unknown: Unknown).
constexpr StopCause stopCauseOf(double value1) {
    const int v = static_cast<int>(value1);
    return v >= 0 && v <= kLastStopCause && v == value1 ? static_cast<StopCause>(v)
                                                        : StopCause::Unknown;
}

// A stable key for the audit trail and the JSON: "therapist", "recording_failed", ...
constexpr std::string_view toKey(StopCause c) {
    switch (c) {
        case StopCause::Unknown:
            return "unknown";
        case StopCause::Therapist:
            return "therapist";
        case StopCause::RecordingFailed:
            return "recording_failed";
        case StopCause::WindowSilent:
            return "window_silent";
        case StopCause::Quit:
            return "quit";
        case StopCause::AssessmentDone:
            return "assessment_done";
    }
    return "unknown";
}

}  // namespace exo::db
