#pragma once
// The emergency stop's one look (large, red, always enabled), for the Session page, the lock
// screen and the session banner, which all show it; and its keys, for the whole window.
#include <functional>

class QPushButton;
class QString;
class QWidget;

namespace exo::ui {

QPushButton* makeEmergencyStopButton(const QString& object_name, QWidget* parent);

// Escape and F12 call `stop` whatever has focus and whichever page is open: shortcuts of
// `window` (a shortcut on a hidden page would not fire while another page is shown).
void addEmergencyStopKeys(QWidget* window, std::function<void()> stop);

}  // namespace exo::ui
