// The application window's watch: the GUI thread owns the stop controls, so its silence is a
// fault of its own. Armed by the GUI only (CommandMailbox::armWindowWatch), paced sessions
// only; the loop reads the beat counter (an atomic) and measures the silence in wall time.
#include "core/runtime/session_loop.h"

namespace exo {

void SessionLoop::watchWindow(double t, double woke) noexcept {
    if (!params_.realtime || !commands_.windowWatched()) return;
    const std::uint64_t beats = commands_.windowBeats();
    if (beats != last_window_beats_) {
        last_window_beats_ = beats;
        last_window_beat_at_ = woke;
        return;
    }
    const double silence = woke - last_window_beat_at_;
    const double limit = params_.safety.window_silence;
    if (silence <= limit || fault_stop_) return;
    const TrajectoryPhase phase = trajectory_.phase();
    const bool stopping = phase == TrajectoryPhase::Decelerating ||
                          phase == TrajectoryPhase::Returning || phase == TrajectoryPhase::AtRest;
    if (handed_over_ && stopping) return;  // already on its way to rest: nothing to stop
    fault_stop_ = true;
    fault_event_ = makeEvent(t, EventCode::WindowSilent, -1, silence, limit,
                             "the application window stopped responding for %.1f s (limit "
                             "%.1f s)",
                             silence, limit);
    publishEvent(fault_event_);
    if (handed_over_) {
        trajectory_.stop();  // the smooth stop and the return to rest
    } else {
        stop_before_handover_ = true;  // nothing has moved yet: end where the arm is
    }
}

}  // namespace exo
