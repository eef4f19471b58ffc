#pragma once
// The Session page's clocks, from the samples it draws: the exercise's own clock tau (the
// trajectory's: a pause holds it; it stops where the exercise ended, so the bar reads the
// stop's time, the one the event list and the records give), and where tau stands still the
// approach's, the pause's and the return to rest's own times.
#include <optional>

#include "core/runtime/session_types.h"

namespace exo::ui {

class SessionClock {
  public:
    void reset(double total_s);
    void setTotal(double total_s) { total_ = total_s; }
    void add(const TelemetrySample& s);

    double exercise() const { return exercise_; }
    double total() const { return total_; }
    double rest() const { return rest_; }
    // The approach's own time while the arm is on it; 0 once the exercise has begun.
    double approach() const { return approaching_ ? approach_ : 0.0; }
    double pause() const { return pause_; }  // the pause going on; 0 when none
    std::optional<double> lastT() const { return last_t_; }

  private:
    double total_ = 0.0;
    double exercise_ = 0.0;
    double rest_ = 0.0;
    double approach_ = 0.0;
    double pause_ = 0.0;
    bool ended_ = false;  // the exercise ended: tau is where it stopped
    bool approaching_ = false;
    std::optional<double> last_t_;
};

}  // namespace exo::ui
