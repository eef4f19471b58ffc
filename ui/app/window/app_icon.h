#pragma once
// The window's icon, drawn as resources/icons/exorehab.svg draws it (the installed desktop
// icon): the station has no SVG image plugin, so the window draws its own at each size.
#include <QIcon>

namespace exo::ui {

QIcon applicationIcon();

}  // namespace exo::ui
