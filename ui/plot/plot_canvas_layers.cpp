// PlotCanvas's on-screen layers: the static layer (axes, grid, labels, legend, markers) drawn
// once into an image, and the curves' settled columns added to a copy of it in batches, so
// that a live frame draws only its newest columns. PDFs never use them (see paint()).
#include <QPaintDevice>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/plot/plot_canvas.h"

namespace exo::ui {

// `rect` in the painter's device coordinates, `r` the same in 1/96 inch (see paint()).
void PlotCanvas::paintCachedLayer(QPainter& p, const QRectF& rect, const QRectF& r) {
    const double dpr = p.device()->devicePixelRatioF();
    const LayerKey key{rect, plotArea_, dpr, yRange_, window_, hasData_, generation_};
    if (layer_.isNull() || !(key == layerKey_)) {
        const QSize size(static_cast<int>(std::ceil(rect.width() * dpr)),
                         static_cast<int>(std::ceil(rect.height() * dpr)));
        if (layer_.size() != size)
            layer_ = QImage(size, QImage::Format_RGB32);  // opaque: a copy, no blend
        layer_.setDevicePixelRatio(dpr);
        QPainter lp(&layer_);
        preparePainter(lp, r);
        drawStaticLayer(lp, r);
        layerKey_ = key;
        ++layerDraws_;
    }
}

// A painter on one of the layers' images: the coordinates of paint()'s `r`.
void PlotCanvas::preparePainter(QPainter& lp, const QRectF& r) const {
    lp.setRenderHint(QPainter::Antialiasing, antialiasing_);
    lp.scale(scale_, scale_);
    lp.translate(-r.topLeft());
}

void PlotCanvas::paintCachedData(QPainter& p, const QRectF& r) {
    // Columns before the newest sample's (in every curve) are settled: no sample reaches them.
    std::size_t settled = std::numeric_limits<std::size_t>::max();
    bool any = false;
    for (const Series& s : series_) {
        std::size_t last = s.columns.size();
        while (last > 0 && s.columns[last - 1].empty()) --last;
        if (last == 0) continue;
        any = true;
        settled = std::min(settled, last - 1);
    }
    if (!any) settled = 0;
    if (dataLayerOf_ != layerDraws_ || !merged_ || settled < committed_) {
        dataLayer_ = layer_.copy();  // the curves are drawn again over the static layer
        dataLayerOf_ = layerDraws_;
        committed_ = 0;
        for (Series& s : series_) s.committedPoints = 0;
    }
    // In batches: a dashed curve's pattern starts again at each batch's first point.
    constexpr std::size_t kBatchColumns = 32;
    if (settled >= committed_ + kBatchColumns || (committed_ == 0 && settled > 0)) {
        QPainter lp(&dataLayer_);
        preparePainter(lp, r);
        drawSeries(lp, committed_ > 0 ? committed_ - 1 : 0, settled, true);
        committed_ = settled;
    }
    p.drawImage(r, dataLayer_);
    drawSeries(p, committed_ > 0 ? committed_ - 1 : 0, std::numeric_limits<std::size_t>::max(),
               false);
}

}  // namespace exo::ui
