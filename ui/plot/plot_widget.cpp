#include "ui/plot/plot_widget.h"

#include <QPaintEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ui/plot/plot_style.h"

namespace exo::ui {

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);  // every pixel is painted: skip the erase
    setObjectName(QStringLiteral("plotWidget"));
    setAccessibleName(tr("Plots"));
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

PlotWidget::~PlotWidget() = default;

PlotCanvas& PlotWidget::addCanvas() {
    canvases_.push_back(std::make_unique<PlotCanvas>());
    canvases_.back()->setLayerCache(layerCache_);
    updateGeometry();
    return *canvases_.back();
}

PlotCanvas& PlotWidget::canvas(int index) {
    return const_cast<PlotCanvas&>(std::as_const(*this).canvas(index));
}

const PlotCanvas& PlotWidget::canvas(int index) const {
    if (index < 0 || index >= canvasCount()) {
        throw std::out_of_range("PlotWidget::canvas: no canvas " + std::to_string(index) +
                                " (there are " + std::to_string(canvasCount()) + ")");
    }
    return *canvases_[static_cast<std::size_t>(index)];
}

void PlotWidget::setGridColumns(int columns) {
    if (columns < 1) {
        throw std::invalid_argument("PlotWidget::setGridColumns: need at least 1 column, got " +
                                    std::to_string(columns));
    }
    gridColumns_ = columns;
    updateGeometry();
    update();
}

void PlotWidget::setWholeSession(bool whole) {
    for (auto& c : canvases_) {
        if (c->timeMode() != TimeMode::Fixed) {
            c->setTimeMode(whole ? TimeMode::WholeSession : TimeMode::Scrolling);
        }
    }
    update();
}

void PlotWidget::setLayerCache(bool on) {
    layerCache_ = on;
    for (auto& c : canvases_) c->setLayerCache(on);
    update();
}

int PlotWidget::lastDrawnPointCount(int canvasIndex, int series) const {
    if (canvasIndex < 0 || canvasIndex >= canvasCount()) return 0;
    return canvases_[static_cast<std::size_t>(canvasIndex)]->lastDrawnPointCount(series);
}

void PlotWidget::renderTo(QPainter& painter, const QRectF& rect) {
    if (canvases_.empty()) {
        painter.fillRect(rect, plot_style::background());
        return;
    }
    // Without the cache, as before it: the whole grid cleared, then every canvas painted.
    if (!layerCache_) painter.fillRect(rect, plot_style::background());
    const int columns = std::min(gridColumns_, canvasCount());
    const int rows = (canvasCount() + columns - 1) / columns;
    // Cells on whole units: each canvas's cached layer is blitted unscaled.
    const auto edge = [](double from, double length, int k, int n) {
        return std::round(from + length * k / n);
    };
    for (int i = 0; i < rows * columns; ++i) {
        const int col = i % columns;
        const int row = i / columns;
        const QRectF cell(QPointF(edge(rect.left(), rect.width(), col, columns),
                                  edge(rect.top(), rect.height(), row, rows)),
                          QPointF(edge(rect.left(), rect.width(), col + 1, columns),
                                  edge(rect.top(), rect.height(), row + 1, rows)));
        if (i < canvasCount()) {
            canvases_[static_cast<std::size_t>(i)]->paint(painter, cell);  // paints every pixel
        } else {
            painter.fillRect(cell, plot_style::background());
        }
    }
}

QSize PlotWidget::minimumSizeHint() const {
    const int columns = std::max(1, std::min(gridColumns_, canvasCount()));
    const int rows = std::max(1, (canvasCount() + columns - 1) / columns);
    return QSize(220 * columns, 140 * rows);
}

QSize PlotWidget::sizeHint() const {
    const int columns = std::max(1, std::min(gridColumns_, canvasCount()));
    const int rows = std::max(1, (canvasCount() + columns - 1) / columns);
    return QSize(480 * columns, 260 * rows);
}

void PlotWidget::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    renderTo(painter, QRectF(rect()));
}

}  // namespace exo::ui
