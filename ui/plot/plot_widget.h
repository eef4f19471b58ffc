#pragma once
// A widget that shows one or more PlotCanvas in a grid (row by row, `columns` wide) and
// paints them when asked: the caller's ~30 Hz timer calls update(). It draws nothing else,
// so renderTo() paints the same grid into a QImage or a PDF page.
#include <QWidget>
#include <memory>
#include <vector>

#include "ui/plot/plot_canvas.h"

namespace exo::ui {

class PlotWidget : public QWidget {
    Q_OBJECT

  public:
    explicit PlotWidget(QWidget* parent = nullptr);
    ~PlotWidget() override;

    PlotCanvas& addCanvas();
    int canvasCount() const { return static_cast<int>(canvases_.size()); }
    // Throws std::out_of_range for an index not in [0, canvasCount()).
    PlotCanvas& canvas(int index);
    const PlotCanvas& canvas(int index) const;

    void setGridColumns(int columns);
    int gridColumns() const { return gridColumns_; }
    // Every canvas: the whole session (true) or the scrolling window (false).
    void setWholeSession(bool whole);

    // Every canvas's static-layer cache (PlotCanvas::setLayerCache), for the new ones too.
    void setLayerCache(bool on);

    // The points the last paint drew for series `series` of canvas `canvas`.
    int lastDrawnPointCount(int canvas, int series) const;

    void renderTo(QPainter& painter, const QRectF& rect);
    QSize minimumSizeHint() const override;
    QSize sizeHint() const override;

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    std::vector<std::unique_ptr<PlotCanvas>> canvases_;
    int gridColumns_ = 1;
    bool layerCache_ = true;
};

}  // namespace exo::ui
