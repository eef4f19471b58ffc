#pragma once
// A column of the window whose content scrolls inside it when the window is small, instead of
// making the window taller than the screen (the window's minimum size stays what the bars and
// the emergency stop need, whatever a result card or a long summary adds).
#include <QString>

class QScrollArea;
class QWidget;

namespace exo::ui {

// `content` goes into the scroll area, resized to its width (no horizontal scrolling).
QScrollArea* scrollColumn(QWidget* content, const QString& object_name, QWidget* parent);

}  // namespace exo::ui
