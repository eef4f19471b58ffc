#pragma once
// The window's File and Help menus: Quit (Ctrl+Q, which closes the window, so that a
// running session is asked about and stopped first), the therapist's manual and About.
class QMainWindow;

namespace exo::ui {

void addFileMenu(QMainWindow& window);
void addHelpMenu(QMainWindow& window);

}  // namespace exo::ui
