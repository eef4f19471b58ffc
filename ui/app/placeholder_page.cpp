#include "ui/app/placeholder_page.h"

#include <QHBoxLayout>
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
    body->setAlignment(Qt::AlignHCenter);
    body->setMaximumWidth(720);  // a readable line length
    QFont bf = body->font();
    bf.setPointSizeF(bf.pointSizeF() * 1.2);
    body->setFont(bf);
    auto* layout = new QVBoxLayout(this);
    layout->addStretch(1);
    layout->addWidget(heading, 0, Qt::AlignHCenter);
    auto* centred = new QHBoxLayout;
    centred->addStretch(1);
    centred->addWidget(body, 4);
    centred->addStretch(1);
    layout->addLayout(centred);
    layout->addStretch(2);
}

}  // namespace exo::ui
