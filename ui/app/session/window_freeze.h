#pragma once
// `--inject window-freeze:MS@S` (the GUI's own injection, for tests of the window's watch):
// the GUI thread blocked MS ms, on purpose, once the exercise's clock reaches S s. The
// session's loop then hears no beat from the window (SessionControl::beat) and must stop.
#include <optional>
#include <string>
#include <vector>

namespace exo::ui {

class WindowFreeze {
  public:
    // None when `text` is another injection; throws std::invalid_argument for a malformed
    // window-freeze (with the form expected).
    static std::optional<WindowFreeze> parse(const std::string& text);
    // Splits --inject's list: the window freezes, and the rest for the session's loop.
    static std::vector<WindowFreeze> take(std::vector<std::string>& injections);

    void rearm() { done_ = false; }  // each session freezes once
    // Blocks the calling (GUI) thread when the exercise clock has reached the time.
    void maybeFreeze(double exercise_s);

    int milliseconds() const { return ms_; }
    double at() const { return at_s_; }

  private:
    WindowFreeze(int ms, double at_s) : ms_(ms), at_s_(at_s) {}
    int ms_ = 0;
    double at_s_ = 0.0;
    bool done_ = false;
};

}  // namespace exo::ui
