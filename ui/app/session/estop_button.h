#pragma once
// The emergency stop's one look (large, red, always enabled), for the Session page, the lock
// screen and the session banner, which all show it; and its keys, for the whole window.
#include <functional>

class QPushButton;
class QString;
class QWidget;

namespace exo::ui {

// `point_size`: its words' size (the banner's, in a single row, is smaller).
QPushButton* makeEmergencyStopButton(const QString& object_name, QWidget* parent,
                                     int point_size = 17);

// Escape and F12 call `stop` whatever has focus and whichever page is open: shortcuts of
// `window` (a shortcut on a hidden page would not fire while another page is shown).
void addEmergencyStopKeys(QWidget* window, std::function<void()> stop);

}  // namespace exo::ui
