#include "ui/app/session/estop_button.h"

#include <QCoreApplication>
#include <QKeySequence>
#include <QPushButton>
#include <QShortcut>
#include <QString>

namespace exo::ui {

QPushButton* makeEmergencyStopButton(const QString& object_name, QWidget* parent, int point_size) {
    auto* b = new QPushButton(
        QCoreApplication::translate("exo::ui::SessionPage", "EMERGENCY STOP\n(Esc or F12)"),
        parent);
    b->setObjectName(object_name);
    b->setAccessibleName(QCoreApplication::translate("exo::ui::SessionPage", "Emergency stop"));
    b->setMinimumHeight(90);
    b->setStyleSheet(
        QStringLiteral("QPushButton { background: #c8102e; color: white; font-size: %1pt; "
                       "font-weight: bold; border: 3px solid #7a0019; border-radius: 8px; } "
                       "QPushButton:pressed { background: #7a0019; }")
            .arg(point_size));
    return b;
}

void addEmergencyStopKeys(QWidget* window, std::function<void()> stop) {
    for (const QKeySequence& key : {QKeySequence(Qt::Key_Escape), QKeySequence(Qt::Key_F12)}) {
        auto* shortcut = new QShortcut(key, window);
        shortcut->setContext(Qt::ApplicationShortcut);  // whatever has focus
        QObject::connect(shortcut, &QShortcut::activated, window, stop);
    }
}

}  // namespace exo::ui
