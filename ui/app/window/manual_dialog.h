#pragma once
// Help > Therapist's manual: the installed manual (<prefix>/share/doc/exorehab/
// therapist-manual.md, docs/manual/ in the source, copied into the build tree's share/doc),
// shown in the application, so that no other program is needed on the station.
#include <QString>

class QWidget;

namespace exo::ui {

// Where the manual is; empty when neither an installed nor a build tree's copy exists.
QString manualPath();
void showManual(QWidget* parent);

}  // namespace exo::ui
