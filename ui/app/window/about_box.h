#pragma once
// Help > About: the version and commit (QCoreApplication::applicationVersion, set by the
// executable), the licences of Qt and the other libraries, and the build's SOUP list (the
// names in docs/safety/soup.yaml, compiled in). The project's own licence is not decided
// yet, and the box says so.
#include <QString>

class QWidget;

namespace exo::ui {

// The box's text (HTML), also for tests.
QString aboutText();
void showAboutBox(QWidget* parent);

}  // namespace exo::ui
