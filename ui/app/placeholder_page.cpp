#include "ui/app/placeholder_page.h"

#include <QLabel>
#include <QVBoxLayout>

namespace exo::ui {

PlaceholderPage::PlaceholderPage(const QString& object_name, const QString& title,
                                 const QString& text, QWidget* parent)
    : QWidget(parent) {
    setObjectName(object_name);
    setAccessibleName(title);
    auto* heading = new QLabel(title, this);
    heading->setObjectName(object_name + QStringLiteral("Title"));
    QFont f = heading->font();
    f.setPointSizeF(f.pointSizeF() * 1.6);
    f.setBold(true);
    heading->setFont(f);
    auto* body = new QLabel(text, this);
    body->setObjectName(object_name + QStringLiteral("Text"));
    body->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addStretch(1);
    layout->addWidget(heading, 0, Qt::AlignHCenter);
    layout->addWidget(body, 0, Qt::AlignHCenter);
    layout->addStretch(2);
}

}  // namespace exo::ui
