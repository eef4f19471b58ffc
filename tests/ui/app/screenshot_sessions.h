#pragma once
// The screenshot tool's real sessions: running, paused, stopped, History, the stopped
// session's report, an assessment and its card (screenshot_sessions.cpp).
#include <QString>

#include "ui_app_fixture.h"

namespace exo::ui::test {

// Saves `prefix`-session-*.png and the rest; the window at the screen's size.
void sessionStateScreens(UiAppFixture& f, const QString& prefix);

}  // namespace exo::ui::test
