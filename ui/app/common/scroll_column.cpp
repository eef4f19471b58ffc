#include "ui/app/common/scroll_column.h"

#include <QScrollArea>

namespace exo::ui {

QScrollArea* scrollColumn(QWidget* content, const QString& object_name, QWidget* parent) {
    auto* area = new QScrollArea(parent);
    area->setObjectName(object_name);
    area->setWidget(content);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    return area;
}

}  // namespace exo::ui
