#include "ui/app/window/app_icon.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

namespace exo::ui {
namespace {

// resources/icons/exorehab.svg, on its 128 x 128 canvas.
QPixmap drawIcon(int size) {
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(size / 128.0, size / 128.0);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0x1f, 0x6f, 0x8b));
    p.drawRoundedRect(QRectF(4, 4, 120, 120), 24, 24);
    // The elbow's range of motion: the SVG's arc from (112, 78) to (76, 36), radius 50, is
    // centred on (62.37, 84.11), the elbow, from 7.0 to 74.2 degrees; then its arrowhead.
    const QColor range(0x9f, 0xe3, 0xd6);
    const QRectF circle(62.37 - 50.0, 84.11 - 50.0, 100.0, 100.0);
    QPainterPath arc;
    arc.arcMoveTo(circle, 7.0);
    arc.arcTo(circle, 7.0, 67.2);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(range, 6, Qt::SolidLine, Qt::RoundCap));
    p.drawPath(arc);
    p.setPen(QPen(range, 2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(range);
    p.drawPolygon(QPolygonF({QPointF(64, 34), QPointF(79, 27), QPointF(78, 44)}));
    // The upper arm and the forearm.
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(Qt::white, 12, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(QPolygonF({QPointF(32, 36), QPointF(62, 84), QPointF(100, 60)}));
    // The shoulder and elbow joints.
    p.setPen(QPen(Qt::white, 4));
    p.setBrush(QColor(0xff, 0xb3, 0x47));
    p.drawEllipse(QPointF(32, 36), 12, 12);
    p.drawEllipse(QPointF(62, 84), 12, 12);
    return pixmap;
}

}  // namespace

QIcon applicationIcon() {
    QIcon icon;
    for (int size : {16, 24, 32, 48, 64, 128, 256}) icon.addPixmap(drawIcon(size));
    return icon;
}

}  // namespace exo::ui
