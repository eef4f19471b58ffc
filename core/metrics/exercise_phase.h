#pragma once
// Which samples of a session are the exercise, for every figure computed over it: the
// metrics of a live session (the ones stored with it) and the report's digest of its log.
// One definition, so that the screen and the PDF never disagree.
#include "core/runtime/session_types.h"

namespace exo {

// The exercise is the time the arm follows the exercise at its pace: state Running, on the
// exercise's clock (t >= 0; Running includes the speed-up after a pause). Left out, because
// a clinician reads "exercise time" and its errors as the time exercised: the approach
// (t < 0: getting to the start posture), pauses (Pausing, Paused: the arm is held still on
// the therapist's request), the stop and the return to rest.
inline bool isExerciseSample(const TelemetrySample& s) noexcept {
    return s.t >= 0.0 && s.state == SessionState::Running;
}

}  // namespace exo
