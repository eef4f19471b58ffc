#include "ui/report/text_table.h"

#include <algorithm>
#include <numeric>

#include <QFontMetricsF>
#include <QPaintDevice>
#include <QPainter>

#include "ui/plot/plot_style.h"

namespace exo::ui {
namespace {

constexpr int kFlags = Qt::TextWordWrap | Qt::AlignTop;

QColor markTint() { return QColor(0xFF, 0xF1, 0xD6); }  // light orange: read as "note this"
QColor headerTint() { return QColor(0xEE, 0xF2, 0xF7); }

}  // namespace

TextTable::TextTable(std::vector<Column> columns, QFont font, QFont header_font)
    : columns_(std::move(columns)), font_(std::move(font)), header_font_(std::move(header_font)) {}

void TextTable::addRow(QStringList cells, bool marked, bool muted) {
    while (cells.size() < static_cast<qsizetype>(columns_.size())) cells.append(QString());
    rows_.push_back({std::move(cells), marked, muted});
}

bool TextTable::hasHeader() const {
    return std::any_of(columns_.begin(), columns_.end(),
                       [](const Column& c) { return !c.title.isEmpty(); });
}

double TextTable::cellPadding(const QPaintDevice* device) const {
    return 1.2 * device->logicalDpiY() / 25.4;  // 1.2 mm
}

std::vector<double> TextTable::widths(double width) const {
    const double total = std::accumulate(columns_.begin(), columns_.end(), 0.0,
                                         [](double s, const Column& c) { return s + c.share; });
    std::vector<double> w;
    for (const Column& c : columns_) w.push_back(width * c.share / total);
    return w;
}

double TextTable::heightOf(const QPaintDevice* device, const QStringList& cells, const QFont& font,
                           double width) const {
    const QFontMetricsF fm(font, device);
    const double pad = cellPadding(device);
    const auto w = widths(width);
    double h = fm.height();
    for (std::size_t i = 0; i < w.size() && i < static_cast<std::size_t>(cells.size()); ++i) {
        const QRectF box = fm.boundingRect(QRectF(0, 0, std::max(1.0, w[i] - 2 * pad), 1e6), kFlags,
                                           cells[static_cast<qsizetype>(i)]);
        h = std::max(h, box.height());
    }
    return h + pad;
}

double TextTable::headerHeight(const QPaintDevice* device, double width) const {
    if (!hasHeader()) return 0.0;
    QStringList titles;
    for (const Column& c : columns_) titles.append(c.title);
    return heightOf(device, titles, header_font_, width);
}

double TextTable::rowHeight(const QPaintDevice* device, int row, double width) const {
    return heightOf(device, rows_[static_cast<std::size_t>(row)].cells, font_, width);
}

int TextTable::rowsThatFit(const QPaintDevice* device, int first, double width,
                           double height) const {
    double used = headerHeight(device, width);
    int n = 0;
    for (int r = first; r < rowCount(); ++r) {
        used += rowHeight(device, r, width);
        if (used > height) break;
        ++n;
    }
    return n;
}

double TextTable::paintCells(QPainter& p, const QStringList& cells, const QFont& font, double x,
                             double y, double width, double height, bool muted) const {
    const double pad = cellPadding(p.device());
    const auto w = widths(width);
    p.setFont(font);
    p.setPen(muted ? plot_style::mutedText() : plot_style::text());
    double cx = x;
    for (std::size_t i = 0; i < w.size(); ++i) {
        const QRectF box(cx + pad, y + pad / 2, std::max(1.0, w[i] - 2 * pad), height - pad / 2);
        p.drawText(box, kFlags | columns_[i].align, cells.value(static_cast<qsizetype>(i)));
        cx += w[i];
    }
    return y + height;
}

double TextTable::paintHeader(QPainter& p, double x, double y, double width) const {
    if (!hasHeader()) return y;
    p.save();
    QStringList titles;
    for (const Column& c : columns_) titles.append(c.title);
    const double h = headerHeight(p.device(), width);
    p.fillRect(QRectF(x, y, width, h), headerTint());
    const double bottom = paintCells(p, titles, header_font_, x, y, width, h);
    p.setPen(QPen(plot_style::frame(), p.device()->logicalDpiY() / 254.0));
    p.drawLine(QPointF(x, bottom), QPointF(x + width, bottom));
    p.restore();
    return bottom;
}

double TextTable::paintRows(QPainter& p, int first, int count, double x, double y,
                            double width) const {
    p.save();
    const double hairline = p.device()->logicalDpiY() / 508.0;  // 0.05 mm
    for (int r = first; r < std::min(rowCount(), first + count); ++r) {
        const Row& row = rows_[static_cast<std::size_t>(r)];
        const double h = rowHeight(p.device(), r, width);
        if (row.marked) p.fillRect(QRectF(x, y, width, h), markTint());
        if (row.marked && mark_frame_.isValid()) {
            p.setPen(QPen(mark_frame_, 4 * hairline));
            p.setBrush(Qt::NoBrush);
            p.drawRect(QRectF(x, y, width, h));
        }
        y = paintCells(p, row.cells, font_, x, y, width, h, row.muted);
        p.setPen(QPen(plot_style::grid(), hairline));
        p.drawLine(QPointF(x, y), QPointF(x + width, y));
    }
    p.restore();
    return y;
}

double TextTable::paint(QPainter& p, double x, double y, double width) const {
    y = paintHeader(p, x, y, width);
    return paintRows(p, 0, rowCount(), x, y, width);
}

}  // namespace exo::ui
