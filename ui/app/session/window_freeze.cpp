#include "ui/app/session/window_freeze.h"

#include <chrono>
#include <stdexcept>
#include <thread>

#include "core/model/plant_params.h"

namespace exo::ui {

std::optional<WindowFreeze> WindowFreeze::parse(const std::string& text) {
    static const std::string kName = "window-freeze:";
    if (text.rfind(kName, 0) != 0) return std::nullopt;
    const auto at = text.find('@');
    double ms = -1.0, s = -1.0;
    if (at != std::string::npos) {
        ms = parseNumberText(text.substr(kName.size(), at - kName.size())).value_or(-1.0);
        s = parseNumberText(text.substr(at + 1)).value_or(-1.0);
    }
    if (!(ms > 0.0) || ms > 60000.0 || !(s >= 0.0)) {
        throw std::invalid_argument(
            "--inject '" + text +
            "': expected window-freeze:MS@SECONDS (the window blocked MS ms, up to 60000, at S s "
            "of the exercise), e.g. window-freeze:2000@2");
    }
    return WindowFreeze(static_cast<int>(ms), s);
}

std::vector<WindowFreeze> WindowFreeze::take(std::vector<std::string>& injections) {
    std::vector<WindowFreeze> out;
    std::vector<std::string> rest;
    for (const std::string& text : injections) {
        if (auto f = parse(text))
            out.push_back(*f);
        else
            rest.push_back(text);
    }
    injections = std::move(rest);
    return out;
}

void WindowFreeze::maybeFreeze(double exercise_s) {
    if (done_ || exercise_s + 1e-9 < at_s_) return;
    done_ = true;
    // On purpose: the whole GUI thread, as a hung window would be.
    std::this_thread::sleep_for(std::chrono::milliseconds(ms_));
}

}  // namespace exo::ui
