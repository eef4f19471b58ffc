#pragma once
// The emergency stop's one look (large, red, always enabled), for the Session page and the
// lock screen, which both show it.
class QPushButton;
class QString;
class QWidget;

namespace exo::ui {

QPushButton* makeEmergencyStopButton(const QString& object_name, QWidget* parent);

}  // namespace exo::ui
